#pragma once
/// Reading a scene: object file + user file into what a renderer needs.
#include <string>

#include "sr/scene/camera.h"
#include "sr/scene/library.h"
#include "sr/scene/scene.h"
#include "sr/scene/user_file.h"

namespace sr {

struct SceneInput {
    Scene scene;
    UserSettings user;
    double parse_seconds = 0, flatten_seconds = 0;
};

/// Reads an object file, or (recognised by content) a mesh file as one object.
ObjectLibrary load_objects(const std::string& path, const Limits& limits);

/// Parses both files and flattens the scene; throws InputError on any bad input.
SceneInput load_scene(const std::string& object_path, const std::string& user_path, const Limits& limits);

}  // namespace sr
