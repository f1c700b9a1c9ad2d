#pragma once
/// Image files: the one writer and reader of both renderers (OpenImageIO, in a module
/// loaded on demand). The output format follows the file's extension, from a fixed list of
/// formats whose writers can be checked end to end; every file is written whole or not at
/// all (sr/util/atomic_file.h).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sr/util/image.h"

namespace sr {

/// What one output extension writes.
struct OutputFormat {
    enum class Encoder {
        Png,     ///< our own, deflated with zlib (the image module where zlib was not found)
        Pnm,     ///< our own
        Module,  ///< OpenImageIO, in the image module
    };
    const char* extension;     ///< lower case, with the dot: ".png"
    Encoder encoder;
    const char* oiio_name;     ///< OpenImageIO's name of the format
    bool float_samples;        ///< stores the clamped intensities as 32-bit floats (else 8 bits)
    bool grey;                 ///< has a one-channel form (else grey is written as 3 equal channels)
    int max_side;              ///< the largest width or height the format (or its library) can store
    std::uint64_t max_bytes;   ///< the largest uncompressed size it can address (0: no limit)
};

/// Every output format, in the order help texts list them.
const std::vector<OutputFormat>& output_formats();
/// The extensions, for help texts: ".png .jpg ... .img".
std::string output_format_list();
/// The format `path`'s extension names (case-insensitive), or null.
const OutputFormat* output_format(const std::string& path);

struct WriteOptions {
    bool mono = false;   ///< one grey channel: 0.2126 R + 0.7152 G + 0.0722 B
    double gamma = 1.0;  ///< 8-bit output stores round(255 · I^(1/gamma))
    /// Extra image attributes (name, value), e.g. the renderer and its options.
    std::vector<std::pair<std::string, std::string>> attributes;
    int threads = 1;  ///< threads the PNG encoder may use (the bytes are the same on any)
};

/// Whether writing `path` needs the image module (OpenImageIO): not for PNG and the PNM
/// family, which the programs encode themselves.
bool needs_image_module(const std::string& path);

/// Starts loading the image reader and writer (OpenImageIO, a shared module) on a thread
/// of its own, so that it is ready by the time the image is: call it as soon as an image
/// that needs it will be written or read. Without it, the first use loads it.
void preload_image_io();

/// Whether `path` can be written as an image: a known extension, a folder that exists and
/// can be written, and not itself a folder; `why` says why not. Call it before rendering.
bool check_output_name(const std::string& path, std::string& why);
/// Whether a width × height image fits the limits of `path`'s format (call
/// check_output_name first); `why` says why not.
bool check_output_size(const std::string& path, int width, int height, std::string& why);

/// Writes `img` to `path`, format by extension (`.img`: binary PNM; `.pgm`: grey), whole or
/// not at all: a failure of any kind leaves `path` as it was and no temporary file.
/// Throws RuntimeFailure on failure.
void write_image(const std::string& path, const Image& img, const WriteOptions& opt);

/// Reads an image file as linear floats (a grey file: three equal channels; extra channels
/// dropped); `channels`, if given, gets the file's channel count. Throws RuntimeFailure.
Image read_image(const std::string& path, int* channels = nullptr);

}  // namespace sr
