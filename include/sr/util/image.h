#pragma once
/// The linear float RGB image both renderers fill, and the window of it a render covers.
#include <cstddef>
#include <glm/vec3.hpp>

#include "sr/util/big_array.h"

namespace sr {

struct Image {
    int width = 0, height = 0;
    /// Row-major, row 0 at the top; clamped intensities 0..1. A BigArray: a 1024x768 image is
    /// 9 MiB, touched first when it is filled.
    BigArray<glm::vec3> pixels;

    Image() = default;
    Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
    /// An image whose pixels are left unset, for a renderer that writes every one: its
    /// pages are first touched by the threads that fill them, not zeroed beforehand.
    static Image unfilled(int w, int h) {
        Image img;
        img.width = w;
        img.height = h;
        img.pixels.resize(static_cast<std::size_t>(w) * h);
        return img;
    }
    glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const glm::vec3& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// A window of pixels [x0, x1) × [y0, y1) of a full image (x right, y down from the top
/// left corner): what `--crop` renders. The empty default means the whole image.
struct PixelWindow {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    /// This window, or the whole width×height image where it is empty.
    PixelWindow or_whole(int width, int height) const { return empty() ? PixelWindow{0, 0, width, height} : *this; }
};

/// Luminance, as --mono writes it (docs/illumination.md).
inline float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace sr
