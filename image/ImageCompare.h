#pragma once
// How far an image is from the reference, in linear float before 8-bit
// quantisation (docs/design.md §5), through OpenImageIO's ImageBufAlgo::compare.
#include "Image.h"

#include <vector>

namespace phongd {

struct CompareMetrics {
    double maxError = 0.0;   // largest per-channel difference
    double meanError = 0.0;  // over the compared pixels and their RGB channels
    double rmsError = 0.0;
    double psnr = 0.0;       // dB, peak 1; infinite for identical images
    double fractionOver1 = 0.0;  // of compared pixels with a channel off by more than 1/255
    double fractionOver4 = 0.0;  // … more than 4/255
    int worstX = 0;
    int worstRow = 0;  // row 0 at the top
    long long pixels = 0;  // how many pixels were compared
};

// Both images have the same size. `excluded` (rows top-down, may be null)
// leaves pixels out, e.g. ReferenceFrame::silhouetteMask() for interior-only
// figures; the metrics are then over the rest.
CompareMetrics compareImages(const Image& test, const Image& reference, const std::vector<bool>* excluded = nullptr);

// The per-pixel largest channel error as a colour ramp (black, red, yellow,
// white), white at `fullScale` and beyond. An Rgba8 image, rows bottom-up.
Image errorHeatmap(const Image& test, const Image& reference, double fullScale);

}  // namespace phongd
