#pragma once
/// Reading a scene: object file + user file into what a renderer needs.
#include <string>

#include "sr/file/user_file.h"
#include "sr/geometry/placed_scene.h"
#include "sr/util/limits.h"

namespace sr {

struct SceneInput {
    PlacedScene scene;
    UserSettings user;
    double parse_seconds = 0;  ///< reading both files
    double place_seconds = 0;  ///< walking the calls into placed copies
};

/// Parses both files (a mesh on `threads`) and places the scene's copies, counting polygons
/// for --max-polygons as `limit` says; throws InputError on any bad input.
SceneInput load_scene(const std::string& object_path, const std::string& user_path, const Limits& limits,
                      PlacedScene::PolygonLimit limit = PlacedScene::PolygonLimit::Placed, int threads = 1);

}  // namespace sr
