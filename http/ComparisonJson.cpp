#include "ComparisonJson.h"

#include "ImageEncoder.h"
#include "PlanJson.h"
#include "SceneParser.h"

#include <cmath>

namespace phongd {

namespace {

nlohmann::json metricsJson(const CompareMetrics& m) {
    return {{"max_error", m.maxError},
            {"mean_error", m.meanError},
            {"rms_error", m.rmsError},
            // JSON has no infinity: identical images report a null PSNR.
            {"psnr_db", std::isfinite(m.psnr) ? nlohmann::json(m.psnr) : nlohmann::json(nullptr)},
            {"fraction_over_1_255", m.fractionOver1},
            {"fraction_over_4_255", m.fractionOver4},
            {"worst_pixel", {{"x", m.worstX}, {"y", m.worstRow}}},
            {"pixels", m.pixels}};
}

}  // namespace

nlohmann::json comparisonJson(const Comparison& c) {
    return {{"method", toString(c.method)},
            {"reference", "reference"},
            {"units", "linear intensity in [0, 1], before 8-bit quantisation; worst_pixel row 0 at the top"},
            {"all", metricsJson(c.all)},
            {"interior", metricsJson(c.interior)},
            {"light_edge_pixels", c.lightEdgePixels},
            {"time_ms", {{"method", c.methodMs}, {"reference", c.referenceMs}}},
            {"plan", planJson(c.plan, c.objectInteriorMax)}};
}

nlohmann::json verificationJson(const VerifiedFrame& frame, double maxError) {
    return {{"measured_error", frame.measuredError},
            {"max_error", maxError},
            {"met", frame.met},
            {"frames", frame.frames},
            {"escalations", frame.frames - 1},
            {"gl_ms", frame.glMs},
            {"reference_ms", frame.referenceMs},
            {"header", verifiedHeader(frame, maxError)}};
}

std::vector<std::uint8_t> heatmapPng(const Comparison& c) {
    // White at 8/255: interior shading errors show, silhouettes saturate.
    const Image map = errorHeatmap(c.methodImage, c.referenceImage, 8.0 / 255.0);
    return encodeImage(map, ImageOptions{}).bytes;
}

}  // namespace phongd
