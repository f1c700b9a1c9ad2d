#pragma once
/// Image differences through OpenImageIO's ImageBufAlgo::compare: RMSE, PSNR, maximum
/// error, and a heat map of where two renders disagree.
#include <cstdint>

#include "sr/util/image.h"

namespace sr {

struct ImageDiff {
    double mean_abs = 0;       ///< mean absolute difference over all channels
    double rmse = 0;           ///< root mean square difference over all channels
    double psnr = 0;           ///< 20·log10(1 / rmse) in dB; +inf for identical images
    double max_error = 0;      ///< largest absolute channel difference
    std::uint64_t pixels = 0;  ///< pixels compared
    std::uint64_t over = 0;    ///< pixels with some channel differing by more than `threshold`
};

/// Compares two images of the same size; `threshold` sets what counts in `over`.
ImageDiff compare_images(const Image& a, const Image& b, double threshold = 8.0 / 255.0);

/// Per pixel, the largest channel difference as a colour ramp: black (0), red, yellow,
/// white (≥ `full_scale`).
Image difference_heatmap(const Image& a, const Image& b, double full_scale = 32.0 / 255.0);

}  // namespace sr
