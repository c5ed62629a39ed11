#pragma once
// Whether a render can finish before its control's deadline, judged on a
// prediction made before any work (plan/CostEstimate.h makes them):
//  - a render predicted beyond kHopelessFactor × the time left is refused
//    up front, with a Scene error and the pointer of what makes it costly;
//  - the rest is worked in pieces of about kChunkMs, the control checked
//    between two of them.
// Every renderer follows these rules, the reference included, which is why
// they live here and not with the cost model.
#include "RenderControl.h"

#include <string>

namespace phongd {

// A render's predicted work: its milliseconds for the threads it will use,
// and the pointer of what to reduce ("/image", "/render/reference_samples").
struct PredictedWork {
    double ms = 0.0;
    std::string pointer = "/image";
};

// A render is refused only when its prediction exceeds this many times the
// time left before the control's deadline, and a second: under that, load
// and overheads the estimate leaves out make it too uncertain to refuse on.
constexpr double kHopelessFactor = 3.0;
constexpr double kHopelessFloorMs = 1000.0;
// The predicted work between two checks of the control.
constexpr double kChunkMs = 40.0;

// Throws RenderError::Kind::Scene at `pointer` when predictedMs is beyond
// kHopelessFactor × the time the control has left and beyond kHopelessFloorMs;
// nothing without a deadline.
void refuseIfHopeless(double predictedMs, const std::string& pointer, const RenderControl& control,
                      const char* what);

}  // namespace phongd
