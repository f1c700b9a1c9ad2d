#include "sr/app/image_file.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <new>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include "image_encoders.h"
#include "image_module.h"
#include "sr/util/atomic_file.h"
#include "sr/util/error.h"

namespace sr {
namespace fs = std::filesystem;

const std::vector<OutputFormat>& output_formats() {
    // Each encoder writes into memory (so that every write to the file is ours, checked);
    // the sides are the limits of each format or of the library that writes or reads it
    // (for PNG libpng's default 1,000,000, which readers keep; libjpeg's 65,500; 16-bit
    // sizes in Targa and GIF; libwebp's 16,383), the byte limits those of 32-bit file
    // offsets (classic TIFF, BMP).
    constexpr int big = 1 << 30;
    constexpr std::uint64_t gib4 = std::uint64_t(1) << 32;
    using E = OutputFormat::Encoder;
    const E png = encoders::have_png() ? E::Png : E::Module;
    static const std::vector<OutputFormat> formats{
        {".png", png, "png", false, true, 1'000'000, 0},
        {".jpg", E::Module, "jpeg", false, true, 65'500, 0},
        {".jpeg", E::Module, "jpeg", false, true, 65'500, 0},
        {".tif", E::Module, "tiff", false, true, big, gib4 - (1 << 20)},
        {".tiff", E::Module, "tiff", false, true, big, gib4 - (1 << 20)},
        {".exr", E::Module, "openexr", true, true, big, 0},
        {".hdr", E::Module, "hdr", true, false, big, 0},
        {".bmp", E::Module, "bmp", false, true, big, gib4 / 2 - (1 << 20)},
        {".tga", E::Module, "targa", false, true, 65'535, 0},
        {".gif", E::Module, "gif", false, false, 65'535, 0},
        {".webp", E::Module, "webp", false, false, 16'383, 0},
        {".ppm", E::Pnm, "pnm", false, true, big, 0},
        {".pgm", E::Pnm, "pnm", false, true, big, 0},
        {".pnm", E::Pnm, "pnm", false, true, big, 0},
        {".img", E::Pnm, "pnm", false, true, big, 0}};
    return formats;
}

std::string output_format_list() {
    std::string list;
    for (const OutputFormat& f : output_formats()) list.append(list.empty() ? "" : " ").append(f.extension);
    return list;
}

const OutputFormat* output_format(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const OutputFormat& f : output_formats())
        if (ext == f.extension) return &f;
    return nullptr;
}

bool needs_image_module(const std::string& path) {
    const OutputFormat* f = output_format(path);
    return !f || f->encoder == OutputFormat::Encoder::Module;
}

void preload_image_io() { image_io::preload(); }

bool check_output_name(const std::string& path, std::string& why) {
    const fs::path p(path);
    std::error_code ec;
    if (path == "-") {
        why = "an image cannot be written to standard output ('-'): name a file, such as out.png";
        return false;
    }
    // A folder (`-o renders`, `-o renders/`) is named as such, not for its lack of an extension.
    if ((fs::is_directory(p, ec) || (!path.empty() && path.back() == '/')) && !AtomicFile::can_write(path, why))
        return false;
    if (!output_format(path)) {
        why = p.extension().empty() ? "output '" + path + "' has no extension to choose a format by (" +
                                          output_format_list() + ")"
                                    : "unknown output format '" + p.extension().string() + "' for '" + path +
                                          "' (known: " + output_format_list() + ")";
        return false;
    }
    return AtomicFile::can_write(path, why);
}

bool check_output_size(const std::string& path, int width, int height, std::string& why) {
    const OutputFormat* f = output_format(path);
    if (!f) return check_output_name(path, why);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width > f->max_side || height > f->max_side) {
        why = std::string("a ") + size + " image is too large for " + f->extension + " (at most " +
              std::to_string(f->max_side) + " pixels a side)";
        return false;
    }
    const std::uint64_t bytes = std::uint64_t(width) * std::uint64_t(height) * (f->float_samples ? 12 : 3);
    if (f->max_bytes && bytes > f->max_bytes) {
        why = std::string("a ") + size + " image is too large for " + f->extension + " (at most " +
              std::to_string(f->max_bytes >> 20) + " MiB uncompressed)";
        return false;
    }
    return true;
}

namespace {

/// The values written for each row: clamped to [0, 1], gamma-encoded for 8-bit formats,
/// grey as the luminance of the clamped colour (docs/tools.md), repeated in 3 channels where the
/// format has no grey form.
struct Rows {
    const Image& img;
    bool mono, encode_gamma;
    int channels;
    float inv_gamma;

    static void fill(void* context, int y, float* row) {
        const Rows& r = *static_cast<const Rows*>(context);
        for (int x = 0; x < r.img.width; ++x) {
            glm::vec3 c = glm::clamp(r.img.at(x, y), 0.0f, 1.0f);
            if (r.encode_gamma) c = glm::pow(c, glm::vec3(r.inv_gamma));
            if (r.mono) c = glm::vec3(std::clamp(luminance(c), 0.0f, 1.0f));
            float* out = row + static_cast<std::ptrdiff_t>(x) * r.channels;
            out[0] = c.r;
            if (r.channels == 3) {
                out[1] = c.g;
                out[2] = c.b;
            }
        }
    }
};

/// Where the encoded bytes go: the file, each write checked. A failure is kept and thrown
/// once the module has returned (no exception crosses the module's C boundary).
struct Sink {
    AtomicFile& file;
    std::exception_ptr failure;

    static int take(void* context, const void* bytes, std::size_t size) {
        Sink& s = *static_cast<Sink*>(context);
        try {
            s.file.write(bytes, size);
            return 1;
        } catch (...) {
            s.failure = std::current_exception();
            return 0;
        }
    }
};

}  // namespace

void write_image(const std::string& path, const Image& img, const WriteOptions& opt) {
    std::string why;
    if (!check_output_name(path, why) || !check_output_size(path, img.width, img.height, why))
        throw RuntimeFailure(why);
    const OutputFormat& f = *output_format(path);
    const sr_image_io_table_v1* io = f.encoder == OutputFormat::Encoder::Module ? &image_io::table() : nullptr;
    const bool mono = opt.mono || std::string(f.extension) == ".pgm";
    Rows rows{img, mono, !f.float_samples && opt.gamma != 1.0, mono && f.grey ? 1 : 3,
              static_cast<float>(1.0 / opt.gamma)};
    // The temporary exists from here on: a signal while the image is encoded or written
    // removes it (AtomicFile).
    AtomicFile file(path);
    if (!io) {
        std::vector<std::uint8_t> bytes;
        const bool ok = f.encoder == OutputFormat::Encoder::Png
                            ? encoders::encode_png(img.width, img.height, rows.channels, Rows::fill, &rows,
                                                   opt.attributes, opt.threads, bytes, why)
                            : encoders::encode_pnm(img.width, img.height, rows.channels, Rows::fill, &rows, bytes, why);
        if (!ok) throw RuntimeFailure("cannot write '" + path + "': " + why);
        file.write(bytes.data(), bytes.size());
        file.commit();
        return;
    }
    std::vector<const char*> attributes;
    for (const auto& [k, v] : opt.attributes) {
        attributes.push_back(k.c_str());
        attributes.push_back(v.c_str());
    }
    Sink sink{file, nullptr};
    char error[512] = "";
    if (!io->encode(path.c_str(), f.oiio_name, img.width, img.height, rows.channels, f.float_samples,
                    rows.encode_gamma ? static_cast<float>(opt.gamma) : 1.0f, Rows::fill, &rows, attributes.data(),
                    static_cast<int>(attributes.size() / 2), Sink::take, &sink, error, sizeof error)) {
        if (sink.failure) std::rethrow_exception(sink.failure);
        throw RuntimeFailure("cannot write '" + path + "': " + error);
    }
    file.commit();
}

Image read_image(const std::string& path, int* channels) {
    struct Buffer {
        std::vector<float> data;
        int width = 0, height = 0, channels = 0;
        static float* get(void* context, int w, int h, int c) {
            Buffer& b = *static_cast<Buffer*>(context);
            try {
                b.data.resize(static_cast<std::size_t>(w) * h * c);
            } catch (const std::bad_alloc&) {
                return nullptr;
            }
            b.width = w;
            b.height = h;
            b.channels = c;
            return b.data.data();
        }
    } buffer;
    char error[512] = "";
    if (!image_io::table().read(path.c_str(), Buffer::get, &buffer, error, sizeof error))
        throw RuntimeFailure("cannot read '" + path + "': " + error);
    Image img(buffer.width, buffer.height);
    const std::size_t n = static_cast<std::size_t>(buffer.channels);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        const float* p = &buffer.data[i * n];
        img.pixels[i] = n >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
    }
    if (channels) *channels = buffer.channels;
    return img;
}

}  // namespace sr
