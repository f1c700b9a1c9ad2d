#pragma once
/// Fingerprints that trace an image back to its input: a 64-bit FNV-1a hash of the
/// flattened scene's bytes, and of the viewing and lighting settings.
#include <cstdint>
#include <string>

#include "sr/geometry/scene.h"
#include "sr/file/user_file.h"

namespace sr {

/// Hash of the world-space vertices, polygon corners and colours (the same for any file
/// layout that flattens to the same scene).
std::uint64_t scene_hash(const Scene& scene);
/// Hash of every value of a user file after defaults, plus `extra` (e.g. command-line options).
std::uint64_t settings_hash(const UserSettings& user, const std::string& extra);
/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace sr
