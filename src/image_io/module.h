#pragma once
/// The image I/O module: the only code that calls OpenImageIO to read or write files. It is
/// a shared object loaded on first use (or ahead of it, in a background thread), because
/// OpenImageIO on Debian 12 brings ~260 shared libraries whose loading costs ~0.35 s of CPU
/// per process: a program that fails on its input, or has not finished rendering yet, need
/// not wait for it. See docs/architecture.md.
#include <string>

#include "sr/app/image_file.h"

namespace sr::image_io {

/// What the module exports, by the one C symbol `sr_image_io_module`.
struct Module {
    int version;  ///< kVersion of the module's build
    /// Whether OpenImageIO can write the format named `format` ("png", "pnm", "exr" ...).
    bool (*can_write)(const std::string& format);
    /// Writes `img` to `path` as `format`: 8-bit (or float for float formats), one grey or
    /// three colour channels, per `opt`. On failure returns false with `error` set.
    bool (*write)(const std::string& path, const std::string& format, bool float_out, const Image& img,
                  const WriteOptions& opt, std::string& error);
    /// Reads `path` as linear floats (grey or the first three channels); `channels` gets the
    /// file's channel count. On failure returns false with `error` set.
    bool (*read)(const std::string& path, Image& img, int& channels, std::string& error);
};

constexpr int kVersion = 1;
constexpr const char* kSymbol = "sr_image_io_module";

}  // namespace sr::image_io
