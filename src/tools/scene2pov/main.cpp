// scene2pov: a scene and its user file as an equivalent POV-Ray 3.7 scene, for comparing
// raca with POV-Ray (docs/performance.md lists what still differs).
//
//   scene2pov SCENE.obj USER.txt [--shadows|--no-shadows] [--size W H] > scene.pov
//   cd "$(dirname scene.pov)" && povray +Iscene.pov +W1024 +H768 -A File_Gamma=1.0
//
// The scene is flattened as raca sees it and written as one mesh2 of flat triangles (each
// polygon fan-triangulated from its first corner), one texture per distinct colour with the
// illumination model's finish (docs/illumination.md), the lights as point light_sources of colour Ip·Lc and the camera as its
// explicit direction, right and up vectors: the exact rays of raca --aa none.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <sstream>

#include "sr/app/command_line.h"
#include "sr/util/atomic_file.h"
#include <glm/geometric.hpp>

#include "sr/geometry/camera.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "text_out.h"

namespace {

using sr::tools::Out;


/// The scene in POV-Ray 3.7 scene language.
void write_pov(const sr::Scene& scene, const sr::UserSettings& user, int width, int height, bool shadows,
               const std::string& source, Out& out) {
    const sr::Camera cam(user, width, height);
    const double aspect = static_cast<double>(width) / height;
    const double half_tan = std::tan(user.fov * std::numbers::pi / 360.0);
    const double hfov = 2.0 * std::atan(half_tan * aspect) * 180.0 / std::numbers::pi;

    // Fan triangles of the non-degenerate polygons, skipping zero-area fan triangles.
    struct Tri {
        std::uint32_t a, b, c, texture;
    };
    std::vector<Tri> tris;
    tris.reserve(scene.polygons.size() * 2);
    std::map<std::array<float, 3>, std::uint32_t> texture_of;
    std::vector<glm::vec3> textures;
    std::uint64_t skipped_polygons = 0;
    for (const sr::Polygon& p : scene.polygons) {
        if (p.degenerate() || p.count < 3) {
            ++skipped_polygons;
            continue;
        }
        const std::array<float, 3> key{p.color.r, p.color.g, p.color.b};
        auto [it, fresh] = texture_of.emplace(key, static_cast<std::uint32_t>(textures.size()));
        if (fresh) textures.push_back(p.color);
        const std::uint32_t a = scene.corners[p.first];
        for (std::uint32_t k = 1; k + 1 < p.count; ++k) {
            const std::uint32_t b = scene.corners[p.first + k], c = scene.corners[p.first + k + 1];
            const glm::dvec3 n = glm::cross(scene.positions[b] - scene.positions[a], scene.positions[c] - scene.positions[a]);
            if (n == glm::dvec3(0.0)) continue;
            tris.push_back({a, b, c, it->second});
        }
    }

    out << "// scene2pov " << source << "\n"
        << "// " << static_cast<std::uint64_t>(scene.polygons.size()) << " polygons as "
        << static_cast<std::uint64_t>(tris.size()) << " triangles";
    if (skipped_polygons) out << " (" << skipped_polygons << " zero-area polygons left out)";
    out << "; shadows " << (shadows ? "on" : "off") << ".\n"
        << "// Render (from this file's folder): povray +I<this file> +W" << width << " +H" << height
        << " -A File_Gamma=1.0\n"
        << "#version 3.7;\n"
        << "global_settings { assumed_gamma 1.0 ambient_light 1 }\n"
        << "#if (abs(image_width / image_height - ";
    out.real(aspect) << ") > 1e-6)\n"
        << "  #warning \"scene2pov: this scene was written for a " << width << "x" << height << " image\"\n"
        << "#end\n\n";

    // Explicit vectors: POV-Ray's ray through image point (x0, y0) in [-0.5, 0.5]² is
    // direction + x0·right + y0·up, so these give raca's rays exactly, whatever POV-Ray's
    // handedness. The vertical fov is user.fov; POV-Ray's `angle` (horizontal) would be hfov.
    out << "// vertical fov " ;
    out.real(user.fov) << " degrees (POV-Ray angle ";
    out.real(hfov, 10) << ")\n"
        << "camera {\n  perspective\n  location ";
    out.vec(cam.eye()) << "\n  direction ";
    out.vec(cam.forward() * (0.5 / half_tan)) << "\n  right ";
    out.vec(cam.right() * aspect) << "\n  up ";
    out.vec(cam.up()) << "\n}\n\n";

    out << "background { color rgb ";
    out.vec(glm::dvec3(user.background)) << " }\n";
    for (const sr::Light& l : user.lights) {
        if (l.intensity == 0) continue;
        out << "light_source { ";
        out.vec(l.position) << " color rgb ";
        out.vec(l.intensity * glm::dvec3(l.color)) << " }\n";
    }
    out << "\n// The paper's model (docs/illumination.md): ambient Ia·C (ambient_light 1), diffuse kd·C·(L·N), phong ks·(R·V)^n\n"
        << "#declare SR_Finish = finish { ambient ";
    out.real(user.ambient) << " diffuse ";
    out.real(user.kd) << " phong ";
    out.real(user.ks) << " phong_size ";
    out.real(user.gloss) << " }\n\n";

    out << "mesh2 {\n  vertex_vectors { " << static_cast<std::uint64_t>(scene.positions.size());
    for (const glm::dvec3& v : scene.positions) {
        out << ",\n    ";
        out.vec(v, 9);  // POV-Ray keeps mesh vertices in single precision
    }
    out << "\n  }\n  texture_list { " << static_cast<std::uint64_t>(textures.size());
    for (const glm::vec3& c : textures) {
        out << ",\n    texture { pigment { color rgb ";
        out.vec(glm::dvec3(c), 9) << " } finish { SR_Finish } }";
    }
    out << "\n  }\n  face_indices { " << static_cast<std::uint64_t>(tris.size());
    for (const Tri& t : tris) out << ",\n    <" << t.a << ',' << t.b << ',' << t.c << ">, " << t.texture;
    out << "\n  }\n";
    if (!shadows) out << "  no_shadow\n";
    out << "}\n";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"scene2pov: writes a scene and its user file as an equivalent POV-Ray 3.7 scene", "scene2pov"};
    std::string scene_path, user_path, output = "-";
    std::vector<int> size;
    bool shadows = true;
    sr::cli::set_conventions(app);
    app.add_option("SCENE", scene_path, "Object file (docs/scene-format.md); - reads standard input")->required();
    app.add_option("USER", user_path, "User file (docs/user-file.md); - reads standard input")->required();
    bool no_shadows = false, shadows_asked = false;
    CLI::Option* on = app.add_flag("--shadows", shadows_asked, "Objects cast shadows (the default)");
    app.add_flag("--no-shadows", no_shadows, "Objects cast no shadows (no_shadow), as raca --no-shadows")->excludes(on);
    app.add_option("--size", size, "Image size the camera is set up for (overrides the user file)")
        ->expected(2)
        ->allow_extra_args(false)
        ->type_name("W H")
        ->transform(sr::cli::whole(1, 1 << 20));
    app.add_option("-o,--output", output, "Output file (written whole or not at all), - for stdout")
        ->type_name("FILE")
        ->capture_default_str();
    app.footer("Example:\n  scene2pov scene.obj user.txt > scene.pov && povray +Iscene.pov +W640 +H480 -A "
               "File_Gamma=1.0\nDifferences from raca's lighting: docs/performance.md");
    if (auto status = sr::cli::parse(app, argc, argv)) return *status;
    shadows = !no_shadows;
    std::string why;
    if (output != "-" && !sr::AtomicFile::can_write(output, why)) {
        std::cerr << "scene2pov: error: " << why << "\n";
        return 1;
    }
    try {
        sr::SceneInput in = sr::load_scene(scene_path, user_path, sr::Limits{});
        const int w = size.empty() ? in.user.width : size[0], h = size.empty() ? in.user.height : size[1];
        const std::string source = scene_path + " " + user_path;
        const sr::Scene flat = sr::flatten(in.scene);
        sr::tools::write_text(output, [&](Out& out) { write_pov(flat, in.user, w, h, shadows, source, out); });
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "scene2pov: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
