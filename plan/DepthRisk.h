#pragma once
// Scenes that are valid but that the depth buffer cannot hold: the warning
// /v1/render and /v1/compare give (Phongd-Warning), beside the budget's.
#include "DepthMapping.h"

#include <string>

namespace phongd {

// Empty, or why surfaces within 0.1 % of their distance may merge or vanish
// in a frame drawn with `convention` over `range` (near and far as fitted to
// the visible objects, DepthMapping.h):
// - standard: the relative step at the far end is far/near · 2⁻²⁴, over 10⁻³
//   once far/near passes 16,777 (a driver without glClipControl);
// - reversed: depth near/z leaves float's normal range (2⁻¹²⁶) once
//   near/far is under it; a driver that flushes denormals drops those
//   fragments altogether.
std::string depthRiskWarning(DepthConvention convention, const DepthInterval& range);

}  // namespace phongd
