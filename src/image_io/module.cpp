// The image I/O module (see module.h): OpenImageIO behind three plain functions.
#include "module.h"

#include <algorithm>
#include <vector>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

namespace {

using sr::Image;

bool can_write(const std::string& format) {
    const bool ok = OIIO::ImageOutput::create(format) != nullptr;
    if (!ok) OIIO::geterror();  // clear the global error
    return ok;
}

bool write(const std::string& path, const std::string& format, bool float_out, const Image& img,
           const sr::WriteOptions& opt, std::string& error) {
    const int channels = opt.mono ? 1 : 3;
    OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, channels, OIIO::TypeDesc::FLOAT));
    std::vector<float> row(static_cast<std::size_t>(img.width) * channels);
    const bool encode = !float_out && opt.gamma != 1.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = glm::clamp(img.at(x, y), 0.0f, 1.0f);
            if (encode) c = glm::pow(c, glm::vec3(static_cast<float>(1.0 / opt.gamma)));
            if (opt.mono) {
                row[x] = std::clamp(sr::luminance(c), 0.0f, 1.0f);
            } else {
                row[3 * x] = c.r;
                row[3 * x + 1] = c.g;
                row[3 * x + 2] = c.b;
            }
        }
        buf.set_pixels(OIIO::ROI(0, img.width, y, y + 1), OIIO::TypeDesc::FLOAT, row.data());
    }
    for (const auto& [k, v] : opt.attributes) buf.specmod().attribute(k, v);
    if (encode) buf.specmod().attribute("oiio:Gamma", static_cast<float>(opt.gamma));
    // 8-bit quantization: round(255 * I), as spec §3 states, done by OIIO's float->uint8 conversion.
    if (buf.write(path, float_out ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8, format)) return true;
    error = buf.geterror();
    const std::string global = OIIO::geterror();
    if (error.empty()) error = global;
    return false;
}

bool read(const std::string& path, Image& img, int& channels, std::string& error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> data(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data())) {
        error = in->geterror();
        return false;
    }
    img = Image(spec.width, spec.height);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        const float* p = &data[i * static_cast<std::size_t>(spec.nchannels)];
        img.pixels[i] = spec.nchannels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
    }
    channels = spec.nchannels;
    return true;
}

const sr::image_io::Module module{sr::image_io::kVersion, can_write, write, read};

}  // namespace

extern "C" __attribute__((visibility("default"))) const sr::image_io::Module* sr_image_io_module() { return &module; }
