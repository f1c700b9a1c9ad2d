#include "sr/app/load.h"

#include <chrono>

#include "sr/file/read_objects.h"

namespace sr {

SceneInput load_scene(const std::string& object_path, const std::string& user_path, const Limits& limits,
                      PlacedScene::PolygonLimit limit, int threads) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    SceneInput in;
    in.user = parse_user_file(user_path, limits.max_file_bytes);
    ObjectLibrary lib = read_objects(object_path, limits, threads);
    auto t1 = clock::now();
    in.scene = PlacedScene(std::move(lib), limit);
    auto t2 = clock::now();
    in.parse_seconds = std::chrono::duration<double>(t1 - t0).count();
    in.place_seconds = std::chrono::duration<double>(t2 - t1).count();
    return in;
}

}  // namespace sr
