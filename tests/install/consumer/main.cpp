// Renders a white square with both installed renderers; prints the centre pixels.
#include <cstdio>

#include "sr/file/library.h"
#include "sr/file/parser.h"
#include "sr/geometry/placed_scene.h"
#include "sr/raca/raycast.h"
#include "sr/softgra/scanline.h"

int main() {
    sr::ObjectLibrary lib;
    sr::parse_object_text("define sq V1 -1 -1 0; V2 1 -1 0; V3 1 1 0; V4 -1 1 0; P white V1 V2 V3 V4; defend;",
                          "sq.obj", lib);
    sr::PlacedScene scene(lib, sr::PlacedScene::PolygonLimit::Placed);
    sr::UserSettings u = sr::parse_user_text("eye 0 0 5\nlook 0 0 0\nambient 0.5\n", "user.txt");
    sr::Image a = sr::softgra::render(scene, u, 8, 8, sr::softgra::Options{});
    sr::Image b = sr::raca::render(scene, u, 8, 8, sr::raca::Options{});
    std::printf("%.3f %.3f\n", a.at(4, 4).x, b.at(4, 4).x);
    return a.at(4, 4).x == 0.5f && b.at(4, 4).x == 0.5f ? 0 : 1;
}
