#include "DepthRisk.h"

#include <cstdio>
#include <limits>

namespace phongd {

std::string depthRiskWarning(DepthConvention convention, const DepthInterval& range) {
    const double ratio = range.farPlane / range.nearPlane;
    const bool risky = convention == DepthConvention::Standard
                           ? ratio > 1e-3 * 16777216.0
                           : 1.0 / ratio < double(std::numeric_limits<float>::min());
    if (!risky) return "";
    char text[240];
    std::snprintf(text, sizeof text,
                  "depth: the visible objects span view depths %.3g to %.3g (far/near %.3g), more than the %s "
                  "depth buffer holds: surfaces closer than 0.1%% of their distance may merge; raise camera.near",
                  range.nearPlane, range.farPlane, ratio,
                  convention == DepthConvention::Standard ? "standard (no glClipControl)" : "reversed-Z float");
    return text;
}

}  // namespace phongd
