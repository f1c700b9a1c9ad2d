#pragma once
// The stored 8-bit values of an image file, read back through OpenImageIO itself.
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace scenetest {

// The stored 8-bit values of an image file, channel by channel.
inline std::vector<int> bytes_of(const std::string& path, int* channels = nullptr) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<unsigned char> data(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, data.data()))
        throw std::runtime_error("cannot read " + path);
    if (channels) *channels = spec.nchannels;
    return std::vector<int>(data.begin(), data.end());
}

}  // namespace scenetest
