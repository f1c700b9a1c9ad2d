#pragma once
/// The linear float RGB image both renderers fill, and its one reader and writer (OpenImageIO).
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace sr {

struct Image {
    int width = 0, height = 0;
    std::vector<glm::vec3> pixels;  ///< row-major, row 0 at the top; clamped intensities 0..1

    Image() = default;
    Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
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

struct WriteOptions {
    bool mono = false;   ///< one grey channel: 0.2126 R + 0.7152 G + 0.0722 B
    double gamma = 1.0;  ///< 8- and 16-bit output stores round(255 · I^(1/gamma))
    /// Extra image attributes (name, value), e.g. the renderer and its options.
    std::vector<std::pair<std::string, std::string>> attributes;
};

/// Starts loading the image reader and writer (OpenImageIO, a shared module) on a thread
/// of its own, so that it is ready by the time the image is: call it as soon as an image
/// will be written. Without it, the first call below loads it.
void preload_image_io();

/// Formats (lower-case extensions, "pnm" for `.img`) that every OpenImageIO build writes, so
/// that checking such an output name does not wait for the image module to load.
const std::vector<std::string>& formats_always_writable();

/// Whether OUT names a format this writer can produce; a message says why not. Call it
/// before rendering so that a bad name fails fast.
bool check_output_name(const std::string& path, std::string& why);

/// Writes `img` to `path`, format by extension (`.img`: binary PNM; `.pgm`: mono), through a
/// temporary file in the same folder renamed on success: a failure leaves `path` as it was.
/// Throws RuntimeFailure on failure.
void write_image(const std::string& path, const Image& img, const WriteOptions& opt);

/// Reads an image file as linear floats (a grey file: three equal channels; extra channels
/// dropped); `channels`, if given, gets the file's channel count. Throws RuntimeFailure.
Image read_image(const std::string& path, int* channels = nullptr);

/// Luminance of spec §4.
inline float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace sr
