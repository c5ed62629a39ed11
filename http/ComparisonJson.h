#pragma once
// The answer of /v1/compare and `phongd compare`, as JSON.
#include "SceneComparison.h"
#include "VerifiedRender.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace phongd {

nlohmann::json comparisonJson(const Comparison& comparison);

// With render.verify: what the loop measured and how often it escalated,
// and the Phongd-Verified-Error line a render of the scene answers with.
nlohmann::json verificationJson(const VerifiedFrame& frame, double maxError);

// The error heat map as a PNG: black for none, white at 8/255 and beyond.
std::vector<std::uint8_t> heatmapPng(const Comparison& comparison);

}  // namespace phongd
