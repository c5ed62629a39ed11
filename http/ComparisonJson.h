#pragma once
// The answer of /v1/compare and `phongd compare`, as JSON.
#include "SceneComparison.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace phongd {

nlohmann::json comparisonJson(const Comparison& comparison);

// The error heat map as a PNG: black for none, white at 8/255 and beyond.
std::vector<std::uint8_t> heatmapPng(const Comparison& comparison);

}  // namespace phongd
