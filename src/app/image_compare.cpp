#include "sr/app/image_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/common.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace sr {

namespace {

OIIO::ImageBuf to_buf(const Image& img) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(OIIO::ROI(0, img.width, 0, img.height), OIIO::TypeDesc::FLOAT, img.pixels.data());
    return buf;
}

}  // namespace

ImageDiff compare_images(const Image& a, const Image& b, double threshold) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
    OIIO::ImageBuf A = to_buf(a), B = to_buf(b);
    OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(A, B, static_cast<float>(threshold), static_cast<float>(threshold));
    ImageDiff d;
    d.mean_abs = r.meanerror;
    d.rmse = r.rms_error;
    // OIIO gives PSNR = inf for identical images; so do we, explicitly.
    d.psnr = r.rms_error == 0 ? std::numeric_limits<double>::infinity() : r.PSNR;
    d.max_error = r.maxerror;
    d.pixels = static_cast<std::uint64_t>(a.width) * static_cast<std::uint64_t>(a.height);
    d.over = static_cast<std::uint64_t>(r.nfail);
    return d;
}

Image difference_heatmap(const Image& a, const Image& b, double full_scale) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const glm::vec3 d = glm::abs(a.pixels[i] - b.pixels[i]);
        const float t = static_cast<float>(std::min(1.0, std::max({d.x, d.y, d.z}) / full_scale)) * 3.0f;
        out.pixels[i] = glm::vec3(std::min(t, 1.0f), std::clamp(t - 1.0f, 0.0f, 1.0f), std::clamp(t - 2.0f, 0.0f, 1.0f));
    }
    return out;
}

}  // namespace sr
