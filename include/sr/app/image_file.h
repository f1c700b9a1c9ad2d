#pragma once
/// Image files: the one reader and writer (OpenImageIO, in a module loaded on demand).
#include <string>
#include <utility>
#include <vector>

#include "sr/util/image.h"

namespace sr {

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

}  // namespace sr
