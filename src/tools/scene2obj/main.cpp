// scene2obj: a scene flattened into one Wavefront OBJ mesh in world space — its vertices,
// their normals (the renderers' smooth normals) and each polygon fan-triangulated from its
// first corner — for viewers and renderers that read OBJ (f3d, Blender, ...).
//
//   scene2obj SCENE.obj USER.txt -o scene-mesh.obj
#include <iostream>
#include <string>

#include "sr/app/command_line.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "sr/geometry/vertex_normals.h"
#include "text_out.h"

namespace {

using sr::tools::Out;

Out& point(Out& out, const char* tag, const glm::dvec3& p) {
    out << tag << ' ';
    out.real(p.x) << ' ';
    out.real(p.y) << ' ';
    out.real(p.z) << '\n';
    return out;
}

/// v and vn lines (one normal per vertex, or with a crease one per corner), then f lines
/// "a//na b//nb c//nc", 1-based. Polygons of zero area are left out, as the renderers do.
void write_obj(const sr::Scene& scene, const std::string& source, Out& out) {
    out << "# " << source << " flattened by scene2obj " SR_VERSION ": " << std::uint64_t{scene.positions.size()}
        << " vertices\n";
    for (const glm::dvec3& p : scene.positions) point(out, "v", p);
    const bool per_corner = !scene.corner_normals.empty();
    if (per_corner) {
        for (const sr::Polygon& p : scene.polygons)
            for (std::uint32_t c = 0; c < p.count; ++c) point(out, "vn", scene.corner_normal(p, c));
    } else {
        // A vertex whose normals cancel takes the normal of the first polygon using it.
        std::vector<glm::dvec3> n = scene.normals;
        for (const sr::Polygon& p : scene.polygons)
            for (std::uint32_t c = 0; c < p.count; ++c)
                if (n[scene.corners[p.first + c]] == glm::dvec3(0.0)) n[scene.corners[p.first + c]] = p.normal;
        for (const glm::dvec3& v : n) point(out, "vn", v);
    }
    std::uint64_t corner = 0;
    for (const sr::Polygon& p : scene.polygons) {
        const std::uint64_t first = corner;
        corner += p.count;
        if (p.degenerate()) continue;
        auto ref = [&](std::uint32_t c) {
            const std::uint64_t v = std::uint64_t{scene.corners[p.first + c]} + 1;
            out << ' ' << v << "//" << (per_corner ? first + c + 1 : v);
        };
        for (std::uint32_t c = 1; c + 1 < p.count; ++c) {
            out << 'f';
            ref(0);
            ref(c);
            ref(c + 1);
            out << '\n';
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"scene2obj: a scene flattened into one Wavefront OBJ mesh in world space (vertices, smooth "
                 "normals, triangles)",
                 "scene2obj"};
    std::string scene_path, user_path, output = "-";
    sr::cli::set_conventions(app);
    app.add_option("SCENE", scene_path, "Object file (docs/scene-format.md); - reads standard input")->required();
    app.add_option("USER", user_path, "User file (docs/user-file.md; its crease angle shapes the normals); - reads "
                                      "standard input")
        ->required();
    app.add_option("-o,--output", output, "Output file (written whole or not at all), - for stdout")
        ->type_name("FILE")
        ->capture_default_str();
    app.footer("Example:\n  scene2obj scene.obj user.txt -o mesh.obj && f3d mesh.obj");
    if (auto status = sr::cli::parse(app, argc, argv)) return *status;
    std::string why;
    if (output != "-" && !sr::AtomicFile::can_write(output, why)) {
        std::cerr << "scene2obj: error: " << why << "\n";
        return 1;
    }
    try {
        sr::SceneInput in = sr::load_scene(scene_path, user_path, sr::Limits{});
        const sr::Scene flat = sr::flatten(in.scene, sr::Crease(in.user.crease));
        sr::tools::write_text(output, [&](Out& out) { write_obj(flat, scene_path, out); });
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "scene2obj: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
