#include "Admission.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace phongd {

void refuseIfHopeless(double predictedMs, const std::string& pointer, const RenderControl& control,
                      const char* what) {
    if (!control.deadline) return;
    const double leftMs =
        std::chrono::duration<double, std::milli>(*control.deadline - RenderControl::Clock::now()).count();
    if (predictedMs <= kHopelessFloorMs || predictedMs <= kHopelessFactor * std::max(leftMs, 0.0)) return;
    char detail[160];
    std::snprintf(detail, sizeof detail, "%s would take about %.0f s on this server, and its deadline allows %.1f s",
                  what, predictedMs / 1000.0, std::max(leftMs, 0.0) / 1000.0);
    throw RenderError(RenderError::Kind::Scene, detail, pointer);
}

}  // namespace phongd
