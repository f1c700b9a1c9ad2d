#pragma once
/// Fingerprints that trace an image back to its input: a 64-bit hash (fingerprint.h) of the
/// placed scene's bytes, of the viewing and lighting settings, and of the image.
#include <cstdint>
#include <string>

#include "sr/geometry/placed_scene.h"
#include "sr/file/user_file.h"
#include "sr/util/fingerprint.h"
#include "sr/util/image.h"

namespace sr {

/// Hash of the objects (vertices, polygon corners, colours) and of every placed copy (its
/// object, matrix and reflection), in the scene's order: the same for any file layout —
/// includes, names, comments — that places the same objects the same way.
std::uint64_t scene_hash(const PlacedScene& scene);
/// Hash of every value of a user file after defaults, plus `extra` (e.g. command-line options).
std::uint64_t settings_hash(const UserSettings& user, const std::string& extra);
/// Hash of an image's float pixels, row after row: the exact output of a render.
std::uint64_t image_hash(const Image& img);

}  // namespace sr
