#pragma once
/// The encoders the programs run themselves, for the formats they write most: PNG (deflated
/// with zlib, in bands on several threads: png_encoder.cpp) and the PNM family (.ppm, .pgm, .pnm and the paper's .img, written directly).
/// They need no OpenImageIO, whose ~260 shared libraries cost a process 0.35–0.45 s of CPU
/// to load — more than rendering a 100k-polygon scene — and store the same 8-bit values it
/// does. Every other format goes through the image module (image_module.h).
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sr::encoders {

/// OpenImageIO's conversion of an intensity to 8 bits (its bulk path, which every row of
/// an image takes), which every encoder here uses: 255·v in float, rounded half away from
/// zero, clamped to [0, 255]. So the bytes are those OpenImageIO writes.
inline std::uint8_t to_byte(float v) {
    const float s = std::round(v * 255.0f);
    return static_cast<std::uint8_t>(s < 0.0f ? 0.0f : s > 255.0f ? 255.0f : s);
}

/// Fills `row` (width × channels floats) with the values of row `y`.
using RowSource = void (*)(void* context, int y, float* row);

/// Whether this build writes PNG itself (zlib was found); else PNG goes through the module.
bool have_png();

/// PNG, 8 bits a channel, `channels` 1 or 3, the attributes as text chunks (the key
/// `ImageDescription` as `Description`, as OpenImageIO names it), deflated on `threads`
/// (the bytes do not depend on how many; `rows` is called from all of them at once).
/// Appends to `out`; false with `error` set on failure (out of memory).
bool encode_png(int width, int height, int channels, RowSource rows, void* context,
                const std::vector<std::pair<std::string, std::string>>& attributes, int threads,
                std::vector<std::uint8_t>& out, std::string& error);

/// Binary PNM: P5 (grey) or P6 (colour), maxval 255.
bool encode_pnm(int width, int height, int channels, RowSource rows, void* context, std::vector<std::uint8_t>& out,
                std::string& error);

}  // namespace sr::encoders
