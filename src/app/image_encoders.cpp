#include "image_encoders.h"

#include <new>
#include <string>

namespace sr::encoders {

bool encode_pnm(int width, int height, int channels, RowSource rows, void* context, std::vector<std::uint8_t>& out,
                std::string& error) {
    try {
        const std::string header = std::string(channels == 1 ? "P5" : "P6") + "\n" + std::to_string(width) + " " +
                                   std::to_string(height) + "\n255\n";
        const std::size_t row_bytes = static_cast<std::size_t>(width) * channels;
        out.reserve(out.size() + header.size() + row_bytes * static_cast<std::size_t>(height));
        out.insert(out.end(), header.begin(), header.end());
        std::vector<float> row(row_bytes);
        for (int y = 0; y < height; ++y) {
            rows(context, y, row.data());
            for (float v : row) out.push_back(to_byte(v));
        }
        return true;
    } catch (const std::bad_alloc&) {
        error = "out of memory";
        return false;
    }
}

#ifndef SR_HAVE_ZLIB

bool have_png() { return false; }

bool encode_png(int, int, int, RowSource, void*, const std::vector<std::pair<std::string, std::string>>&, int,
                std::vector<std::uint8_t>&, std::string& error) {
    error = "this build writes PNG through the image module only";
    return false;
}

#endif

}  // namespace sr::encoders
