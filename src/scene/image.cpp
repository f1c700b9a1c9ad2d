#include "sr/scene/image.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include "sr/scene/error.h"

namespace sr {
namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

/// The OpenImageIO format to use for `path`: "pnm" for the paper's `.img`, else by extension.
std::string format_for(const std::string& path) {
    std::string ext = lower_extension(path);
    return ext == ".img" ? "pnm" : ext.empty() ? "" : ext.substr(1);
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr" || ext == ".pfm"; }

}  // namespace

bool check_output_name(const std::string& path, std::string& why) {
    std::string fmt = format_for(path);
    if (fmt.empty()) {
        why = "output '" + path + "' has no extension to choose a format by (.png, .exr, .img, ...)";
        return false;
    }
    auto out = OIIO::ImageOutput::create(fmt);
    if (!out) {
        why = "unknown output format '." + fmt + "' for '" + path + "'";
        OIIO::geterror();  // clear the global error
        return false;
    }
    fs::path parent = fs::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec)) {
        why = "output folder '" + parent.string() + "' does not exist";
        return false;
    }
    return true;
}

void write_image(const std::string& path, const Image& img, const WriteOptions& opt) {
    std::string why;
    if (!check_output_name(path, why)) throw RuntimeFailure(why);
    const std::string ext = lower_extension(path);
    const bool mono = opt.mono || ext == ".pgm";
    const bool float_out = is_float_format(ext);
    const int channels = mono ? 1 : 3;

    OIIO::ImageSpec spec(img.width, img.height, channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    std::vector<float> row(static_cast<std::size_t>(img.width) * channels);
    const bool encode = !float_out && opt.gamma != 1.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = glm::clamp(img.at(x, y), 0.0f, 1.0f);
            if (encode) c = glm::pow(c, glm::vec3(static_cast<float>(1.0 / opt.gamma)));
            if (mono) {
                row[x] = std::clamp(luminance(c), 0.0f, 1.0f);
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

    // Temporary file beside the output, with the same extension so the format matches.
    fs::path target(path);
    std::string tmp_name(1, '.');
    tmp_name.append(target.stem().string()).append(".tmp").append(std::to_string(::getpid()));
    tmp_name.append(target.extension().string());
    const fs::path tmp = target.parent_path() / tmp_name;
    const std::string fmt = format_for(path);
    // 8-bit quantization: round(255 * I), as spec §3 states, done by OIIO's float->uint8 conversion.
    bool ok = buf.write(tmp.string(), float_out ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8, fmt);
    if (!ok) {
        std::string err = buf.geterror();
        std::string global = OIIO::geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        throw RuntimeFailure("cannot write '" + path + "': " + (err.empty() ? global : err));
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw RuntimeFailure("cannot write '" + path + "': " + ec.message());
    }
}

}  // namespace sr
