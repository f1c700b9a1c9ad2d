#pragma once
/// Reading a scene: object file + user file into what a renderer needs.
#include <string>

#include "sr/file/user_file.h"
#include "sr/geometry/scene.h"
#include "sr/util/limits.h"

namespace sr {

struct SceneInput {
    Scene scene;
    UserSettings user;
    double parse_seconds = 0, flatten_seconds = 0;
};

/// Parses both files and flattens the scene; throws InputError on any bad input.
SceneInput load_scene(const std::string& object_path, const std::string& user_path, const Limits& limits);

}  // namespace sr
