// osmesa_gouraud: softgra's Gouraud scan conversion against Mesa's llvmpipe (through OSMesa)
// on the same triangles, seen by the same camera, with the same per-vertex intensities.
//
// Both draw the scene's polygons with smooth shading and a depth test at W×H and at
// 3W×3H; softgra's 3×3 mode sums the 3×3 samples of each pixel itself, llvmpipe's
// 3W×3H frame is read back (glReadPixels) and box-filtered 3×3 on the CPU with the same
// thread count. The vertex intensities are the model of docs/illumination.md at each polygon corner with
// its vertex normal (what softgra --shading gouraud computes); they are computed once on
// the CPU for Mesa and left out of its frame time, while softgra's render time includes
// computing them. Prints `key: value` lines and, with --table, appends markdown rows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <CLI/CLI.hpp>

#include "bench_util.h"
#include "sr/util/parallel.h"
#include "sr/app/image_compare.h"
#include "sr/app/image_file.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "sr/geometry/camera.h"
#include "sr/geometry/shading.h"
#include "sr/softgra/scanline.h"

namespace {

/// The scene as GL arrays: one vertex per polygon corner (its Gouraud intensity depends on
/// which side of the polygon the eye sees), fan triangles as indices.
struct Mesh {
    std::vector<float> positions, colors;  // xyz, rgb
    std::vector<unsigned> indices;
};

Mesh build_mesh(const sr::Scene& s, const sr::UserSettings& u, int threads) {
    const sr::Lighting lighting(u);
    Mesh m;
    std::vector<std::uint32_t> base(s.polygons.size(), 0);
    std::uint32_t nv = 0;
    for (std::size_t i = 0; i < s.polygons.size(); ++i) {
        base[i] = nv;
        if (!s.polygons[i].degenerate() && s.polygons[i].count >= 3) nv += s.polygons[i].count;
    }
    m.positions.resize(3 * static_cast<std::size_t>(nv));
    m.colors.resize(3 * static_cast<std::size_t>(nv));
    sr::parallel_chunks(s.polygons.size(), 1024, threads, [&](std::size_t first, std::size_t end, int, int) {
        sr::ShadeCounts counts;
        for (std::size_t i = first; i < end; ++i) {
            const sr::Polygon& p = s.polygons[i];
            if (p.degenerate() || p.count < 3) continue;
            const double facing = glm::dot(p.normal, u.eye) - p.offset >= 0 ? 1.0 : -1.0;
            for (std::uint32_t k = 0; k < p.count; ++k) {
                const glm::dvec3& q = s.corner_position(p, k);
                const glm::vec3 col = sr::illuminate(lighting, q, facing * s.corner_normal(p, k),
                                                     glm::normalize(u.eye - q), p.color, sr::NoShadows{}, counts);
                const std::size_t v = 3 * static_cast<std::size_t>(base[i] + k);
                m.positions[v + 0] = static_cast<float>(q.x);
                m.positions[v + 1] = static_cast<float>(q.y);
                m.positions[v + 2] = static_cast<float>(q.z);
                m.colors[v + 0] = col.r;
                m.colors[v + 1] = col.g;
                m.colors[v + 2] = col.b;
            }
        }
    });
    for (const bench::FanTriangle& t : bench::fan_triangles(s)) {
        const std::uint32_t b = base[t.polygon];
        m.indices.insert(m.indices.end(), {b, b + t.k1, b + t.k1 + 1});
    }
    return m;
}

/// Column-major GL matrices for sr::Camera: eye space (right, up, -forward) and a
/// projection whose window coordinates equal Camera::to_image (y flipped: GL's row 0 is
/// the bottom one).
void camera_matrices(const sr::Camera& cam, double near, double far, double mv[16], double proj[16]) {
    const glm::dvec3 &r = cam.right(), &u = cam.up(), &f = cam.forward(), &e = cam.eye();
    const double rows[3][4] = {{r.x, r.y, r.z, -glm::dot(r, e)},
                               {u.x, u.y, u.z, -glm::dot(u, e)},
                               {-f.x, -f.y, -f.z, glm::dot(f, e)}};
    for (int c = 0; c < 4; ++c) {
        for (int rr = 0; rr < 3; ++rr) mv[4 * c + rr] = rows[rr][c];
        mv[4 * c + 3] = c == 3 ? 1.0 : 0.0;
    }
    std::fill(proj, proj + 16, 0.0);
    proj[0] = 2.0 * cam.scale() / cam.width();
    proj[5] = 2.0 * cam.scale() / cam.height();
    proj[10] = -(far + near) / (far - near);
    proj[11] = -1.0;
    proj[14] = -2.0 * far * near / (far - near);
}

/// The GL frame read back, top row first, as a float image.
sr::Image to_image(const std::vector<unsigned char>& rgba, int w, int h) {
    sr::Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = &rgba[4 * (static_cast<std::size_t>(h - 1 - y) * w + x)];
            img.at(x, y) = glm::vec3(p[0], p[1], p[2]) / 255.0f;
        }
    return img;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"osmesa_gouraud: softgra Gouraud against Mesa llvmpipe (OSMesa) on the same triangles", "osmesa_gouraud"};
    std::string obj, user_path, label, table, images;
    std::vector<int> size;
    int threads = 2, runs = 5;
    app.add_option("scene", obj, "Object file")->required();
    app.add_option("user", user_path, "User file")->required();
    app.add_option("--size", size, "Image size (default: the user file's)")->expected(2);
    app.add_option("--threads", threads, "softgra threads, LP_NUM_THREADS unless set, filter threads")
        ->capture_default_str();
    app.add_option("--runs", runs, "Timed frames of each (median)")->capture_default_str();
    app.add_option("--label", label, "Scene label for --table");
    app.add_option("--table", table, "Append markdown table rows to this file");
    app.add_option("--images", images, "Write the four images with this path prefix");
    CLI11_PARSE(app, argc, argv);
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);

    const std::optional<sr::SceneInput> loaded = bench::load(obj, user_path);
    if (!loaded) return 2;
    const sr::SceneInput& in = *loaded;
    const sr::Scene scene = sr::flatten(in.scene);
    const int w = size.empty() ? in.user.width : size[0], h = size.empty() ? in.user.height : size[1];

    double t0 = bench::now_seconds();
    const Mesh mesh = build_mesh(scene, in.user, threads);
    const double vertex_shading = bench::now_seconds() - t0;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) {
        std::cerr << "osmesa_gouraud: OSMesaCreateContextExt failed\n";
        return 1;
    }
    const int sw = 3 * w, sh = 3 * h;
    std::vector<unsigned char> fb(4 * static_cast<std::size_t>(sw) * sh), readback(fb.size());
    if (!OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, w, h)) {
        std::cerr << "osmesa_gouraud: OSMesaMakeCurrent failed\n";
        return 1;
    }
    const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

    // Upload once: positions and colours in one buffer, indices in another.
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    const std::size_t pbytes = mesh.positions.size() * sizeof(float), cbytes = mesh.colors.size() * sizeof(float);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pbytes + cbytes), nullptr, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(pbytes), mesh.positions.data());
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(pbytes), static_cast<GLsizeiptr>(cbytes), mesh.colors.data());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(unsigned)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glColorPointer(3, GL_FLOAT, 0, reinterpret_cast<const void*>(pbytes));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glClearColor(in.user.background.r, in.user.background.g, in.user.background.b, 1.0f);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    // Depth range around the scene's bounding sphere.
    const sr::Sphere& world = scene.nodes[0].sphere;
    const double dist = glm::length(world.center - in.user.eye);
    const double scene_size = dist + world.radius;
    const double near = std::max(1e-4 * scene_size, 0.9 * (dist - world.radius));
    const double far = 1.1 * scene_size;

    struct Frame {
        double draw = 0, read = 0, filter = 0;
        double total() const { return draw + read + filter; }
    };
    // One GL frame at s×(w×h): clear, draw, finish, read back, and for s = 3 the box filter.
    // The context is bound to the frame size (and warmed up) before the timed frames.
    auto bind = [&](int s) {
        const int fw = s * w, fh = s * h;
        OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, fw, fh);
        glViewport(0, 0, fw, fh);
        const sr::Camera cam(in.user, fw, fh);
        double mv[16], proj[16];
        camera_matrices(cam, near, far, mv, proj);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(proj);
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixd(mv);
    };
    auto gl_frame = [&](int s, sr::Image* out) {
        const int fw = s * w, fh = s * h;
        Frame f;
        double t = bench::now_seconds();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        glFinish();
        f.draw = bench::now_seconds() - t;
        t = bench::now_seconds();
        glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
        f.read = bench::now_seconds() - t;
        if (s == 1) {
            if (out) *out = to_image(readback, w, h);
            return f;
        }
        t = bench::now_seconds();
        sr::Image img(w, h);
        sr::parallel_for(h, threads, [&](int y, int) {
            for (int x = 0; x < w; ++x) {
                unsigned sum[3] = {0, 0, 0};
                for (int j = 0; j < 3; ++j) {
                    const unsigned char* p = &readback[4 * (static_cast<std::size_t>(fh - 1 - (3 * y + j)) * fw + 3 * x)];
                    for (int i = 0; i < 3; ++i)
                        for (int c = 0; c < 3; ++c) sum[c] += p[4 * i + c];
                }
                img.at(x, y) = glm::vec3(sum[0], sum[1], sum[2]) / (9.0f * 255.0f);
            }
        });
        f.filter = bench::now_seconds() - t;
        if (out) *out = std::move(img);
        return f;
    };
    auto softgra = [&](int s, sr::Image* out) {
        sr::softgra::Options opt;
        opt.shading = sr::softgra::Shading::Gouraud;
        opt.supersample = s;
        opt.threads = threads;
        const double t = bench::now_seconds();
        sr::Image img = sr::softgra::render(in.scene, in.user, w, h, opt);
        const double dt = bench::now_seconds() - t;
        if (out) *out = std::move(img);
        return dt;
    };

    sr::Image gl_img[2], sg_img[2];
    double first_frame = 0;
    std::vector<double> sg_t[2], gl_draw[2], gl_read[2], gl_filter[2], gl_total[2];
    for (int k = 0; k < 2; ++k) {
        const int s = k == 0 ? 1 : 3;
        bind(s);
        t0 = bench::now_seconds();
        gl_frame(s, &gl_img[k]);  // the first frame compiles the shaders and uploads the buffers
        if (k == 0) first_frame = bench::now_seconds() - t0;
        softgra(s, &sg_img[k]);
        // Alternate the two, frame by frame, so that a load change hits both alike.
        for (int r = 0; r < runs; ++r) {
            sg_t[k].push_back(softgra(s, nullptr));
            const Frame f = gl_frame(s, nullptr);
            gl_draw[k].push_back(f.draw);
            gl_read[k].push_back(f.read);
            gl_filter[k].push_back(f.filter);
            gl_total[k].push_back(f.total());
        }
    }
    const sr::Image &gl1 = gl_img[0], &gl3 = gl_img[1], &sg1 = sg_img[0], &sg3 = sg_img[1];
    const sr::ImageDiff d1 = sr::compare_images(sg1, gl1), d3 = sr::compare_images(sg3, gl3);
    if (!images.empty()) {
        sr::write_image(images + "softgra-1x1.png", sg1, {});
        sr::write_image(images + "llvmpipe-1x1.png", gl1, {});
        sr::write_image(images + "softgra-3x3.png", sg3, {});
        sr::write_image(images + "llvmpipe-3x3.png", gl3, {});
    }
    OSMesaDestroyContext(ctx);

    std::printf("renderer: %s\npolygons: %zu\ntriangles: %zu\nthreads: %d\nruns: %d\n", renderer.c_str(),
                scene.polygons.size(), mesh.indices.size() / 3, threads, runs);
    std::printf("mesa.vertex_shading_cpu_s: %.6f\nmesa.first_frame_s: %.6f\n", vertex_shading, first_frame);
    const char* names[2] = {"1x1", "3x3"};
    for (int k = 0; k < 2; ++k) {
        const double sg = bench::median(sg_t[k]), gl = bench::median(gl_total[k]);
        std::printf("%s.softgra_render_s: %.6f\n%s.mesa_draw_s: %.6f\n%s.mesa_readback_s: %.6f\n%s.mesa_filter_s: %.6f\n",
                    names[k], sg, names[k], bench::median(gl_draw[k]), names[k], bench::median(gl_read[k]), names[k],
                    bench::median(gl_filter[k]));
        std::printf("%s.mesa_total_s: %.6f\n%s.ratio_softgra_mesa: %.3f\n%s.rmse: %.5f\n", names[k], gl, names[k],
                    sg / gl, names[k], (k == 0 ? d1 : d3).rmse);
    }
    if (!table.empty()) {
        std::ofstream t(table, std::ios::app);
        for (int k = 0; k < 2; ++k) {
            const double sg = bench::median(sg_t[k]), gl = bench::median(gl_total[k]);
            char row[512];
            std::snprintf(row, sizeof row, "| %s | %zu | %s | %dx%d | %.1f | %.1f + %.1f + %.1f = %.1f | %.2f | %.4f |\n",
                          label.c_str(), scene.polygons.size(), k == 0 ? "none" : "3x3", (k == 0 ? 1 : 3) * w,
                          (k == 0 ? 1 : 3) * h, 1e3 * sg, 1e3 * bench::median(gl_draw[k]),
                          1e3 * bench::median(gl_read[k]), 1e3 * bench::median(gl_filter[k]), 1e3 * gl, sg / gl,
                          (k == 0 ? d1 : d3).rmse);
            t << row;
        }
    }
    return 0;
}
