#pragma once
/// Fingerprints that trace an image back to its input: a 64-bit FNV-1a hash of the
/// flattened scene's bytes, of the viewing and lighting settings, and of the image.
#include <cstdint>
#include <string>

#include "sr/geometry/scene.h"
#include "sr/file/user_file.h"
#include "sr/util/fnv.h"
#include "sr/util/image.h"

namespace sr {

/// Hash of the world-space vertices, polygon corners and colours (the same for any file
/// layout that flattens to the same scene).
std::uint64_t scene_hash(const Scene& scene);
/// Hash of every value of a user file after defaults, plus `extra` (e.g. command-line options).
std::uint64_t settings_hash(const UserSettings& user, const std::string& extra);
/// Hash of an image's float pixels, row after row: the exact output of a render.
std::uint64_t image_hash(const Image& img);

}  // namespace sr
