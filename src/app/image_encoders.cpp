#include "image_encoders.h"

#include <csetjmp>
#include <new>
#include <string>

#ifdef SR_HAVE_PNG
#include <png.h>
#endif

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

#ifdef SR_HAVE_PNG

bool have_png() { return true; }

namespace {

struct Output {
    std::vector<std::uint8_t>* bytes;
    bool out_of_memory = false;
};

extern "C" void write_bytes(png_structp png, png_bytep data, png_size_t n) {
    Output& o = *static_cast<Output*>(png_get_io_ptr(png));
    try {
        o.bytes->insert(o.bytes->end(), data, data + n);
    } catch (const std::bad_alloc&) {
        o.out_of_memory = true;
        png_error(png, "out of memory");  // longjmps back into encode_png
    }
}

extern "C" void flush_bytes(png_structp) {}

}  // namespace

bool encode_png(int width, int height, int channels, RowSource rows, void* context,
                const std::vector<std::pair<std::string, std::string>>& attributes, std::vector<std::uint8_t>& out,
                std::string& error) {
    // Everything with a destructor is made before setjmp: a libpng error longjmps back
    // here, past no constructor.
    std::vector<float> row;
    std::vector<std::uint8_t> bytes;
    std::vector<png_text> texts;
    std::vector<std::string> keys;
    Output output{&out};
    try {
        row.resize(static_cast<std::size_t>(width) * channels);
        bytes.resize(row.size());
        for (const auto& [k, v] : attributes) keys.push_back(k == "ImageDescription" ? "Description" : k.substr(0, 79));
        texts.resize(attributes.size());
        // Room for the whole file at once: the deflated rows are smaller than the raw ones,
        // and room reserved but not written costs no memory, where growing by doubling
        // would copy the file several times into fresh pages.
        out.reserve(out.size() + 4096 + static_cast<std::size_t>(height) * (row.size() + 1));
    } catch (const std::bad_alloc&) {
        error = "out of memory";
        return false;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        error = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        error = output.out_of_memory ? "out of memory" : "the PNG encoder failed";
        return false;
    }
    png_set_write_fn(png, &output, write_bytes, flush_bytes);
    // One filter (each row against the row above) and fast deflate: libpng's default tries
    // all five filters on every row and deflates at level 6, several times the time for a
    // file a fifth smaller (a rendered 1024x768 image: about 0.1 s against 0.02 s).
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(png, 2);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    for (std::size_t i = 0; i < attributes.size(); ++i) {
        texts[i].compression = PNG_TEXT_COMPRESSION_NONE;
        texts[i].key = const_cast<char*>(keys[i].c_str());
        texts[i].text = const_cast<char*>(attributes[i].second.c_str());
        texts[i].text_length = attributes[i].second.size();
    }
    if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) {
        rows(context, y, row.data());
        for (std::size_t i = 0; i < row.size(); ++i) bytes[i] = to_byte(row[i]);
        png_write_row(png, bytes.data());
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

#else

bool have_png() { return false; }

bool encode_png(int, int, int, RowSource, void*, const std::vector<std::pair<std::string, std::string>>&,
                std::vector<std::uint8_t>&, std::string& error) {
    error = "this build writes PNG through the image module only";
    return false;
}

#endif

}  // namespace sr::encoders
