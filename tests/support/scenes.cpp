#include "support/scenes.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

namespace ref {

Params unlit(dvec3 eye, dvec3 look) {
    Params s;
    s.eye = eye;
    s.look = look;
    s.ambient = 1;
    s.kd = 0;
    s.ks = 0;
    s.background = rgb(0, 0, 0);
    return s;
}

Mesh cube(dvec3 c, double h, const Color& cx, const Color& cy, const Color& cz) {
    Mesh m;
    const double x0 = c.x - h, x1 = c.x + h, y0 = c.y - h, y1 = c.y + h, z0 = c.z - h, z1 = c.z + h;
    m.poly(cz, {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}});  // +z
    m.poly(cz, {{x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}});  // -z
    m.poly(cx, {{x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}});  // +x
    m.poly(cx, {{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}});  // -x
    m.poly(cy, {{x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}});  // +y
    m.poly(cy, {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}});  // -y
    return m;
}

Mesh checker(int n, double side, double y0, const Color& a, const Color& b) {
    Mesh m;
    const double o = -0.5 * n * side;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k)
            m.rect_y((i + k) % 2 ? b : a, o + i * side, o + k * side, o + (i + 1) * side, o + (k + 1) * side, y0);
    return m;
}

Mesh globe(dvec3 c, double r, int bands, int slices, const Color& color) {
    auto at = [&](int i, int j) {
        if (i == 0 || i == bands) return c + dvec3(0, i == 0 ? r : -r, 0);  // the poles: one point each
        const double theta = std::numbers::pi * i / bands, phi = 2 * std::numbers::pi * (j % slices) / slices;
        return c + r * dvec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    Mesh m;
    for (int i = 0; i < bands; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i == 0) m.poly(color, {at(0, j), at(1, j + 1), at(1, j)});
            else if (i == bands - 1) m.poly(color, {at(i, j), at(i, j + 1), at(bands, j)});
            else m.poly(color, {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
        }
    return m;
}

Mesh cube_on_checker() {
    Mesh m = checker(8, 0.75, 0.0, rgb(230, 230, 230), rgb(60, 90, 160));
    m.append(cube({0.2, 0.7, -0.3}, 0.7, rgb(220, 60, 40), rgb(240, 200, 40), rgb(200, 120, 40)));
    return m;
}

Params cube_on_checker_view() {
    return {.eye = {1.5, 3.5, 6.0}, .look = {0, 0.4, 0}, .fov = 45,
            .lights = {{{4, 6, 5}, 0.7, rgb(255, 255, 255)}, {{-5, 4, 2}, 0.4, rgb(255, 220, 180)}},
            .ambient = 0.15, .kd = 0.65, .ks = 0.3, .gloss = 20, .shadow = 0.4, .background = rgb(10, 20, 40)};
}

Mesh floor_and_square(const Color& c, double x0, double z0, double x1, double z1) {
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -3, -3, 3, 3, 0);
    m.rect_y(c, x0, z0, x1, z1, 1);
    return m;
}

Mesh closed_cube() { return cube({0, 0, 0}, 1, rgb(220, 80, 60), rgb(80, 200, 90), rgb(90, 110, 230)); }

Params inside_closed_cube_view() {
    return {.eye = {0.2, 0.1, 0.3}, .look = {0.5, 0.2, -1}, .fov = 100,
            .lights = {{{-0.3, 0.5, 0.2}, 0.8}}};
}

bool CoplanarPair::in_overlap(const dvec3& p) const {
    const dvec2 q(glm::dot(p, e1), glm::dot(p, e2));
    return !(q.x < -0.4 || q.x > 0.4 || q.y < -0.4 || q.y > 0.4);
}

CoplanarPair coplanar_pair(bool swapped) {
    CoplanarPair c;
    c.swapped = swapped;
    const dvec3 n = glm::normalize(dvec3(0.3, 0.4, 0.866));
    c.e1 = glm::normalize(glm::cross(dvec3(0, 1, 0), n));
    c.e2 = glm::cross(n, c.e1);
    auto square = [&](double a0, double b0, double a1, double b1) {
        return std::vector<dvec3>{a0 * c.e1 + b0 * c.e2, a1 * c.e1 + b0 * c.e2, a1 * c.e1 + b1 * c.e2,
                                  a0 * c.e1 + b1 * c.e2};
    };
    const auto a = square(-1, -1, 0.4, 0.4), b = square(-0.4, -0.4, 1, 1);
    c.mesh.poly(swapped ? kGreen : kRed, swapped ? b : a);
    c.mesh.poly(swapped ? kRed : kGreen, swapped ? a : b);
    return c;
}

Params coplanar_pair_view() {
    Params s = unlit({0.2, 0.3, 4}, {0, 0, 0});
    s.lights = {{{1, 1, 3}, 0.5}};
    s.ambient = 0.3;
    s.kd = 0.5;
    return s;
}

std::string sheet_definition(const std::string& name, int columns, int rows, double step,
                             const std::function<double(int, int)>& height, const std::function<bool(int)>& quads) {
    std::string text = "define " + name + "\n";
    auto vname = [&](int i, int j) {
        std::string v = "V";  // not "V" + …: GCC 12 warns falsely of an overlap there (-Wrestrict)
        return v += std::to_string(j * (columns + 1) + i + 1);
    };
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= columns; ++i)
            text += "  " + vname(i, j) + " " + std::to_string(i * step) + " " + std::to_string(j * step) + " " +
                    std::to_string(height(i, j)) + ";\n";
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const std::string a = vname(i, j), b = vname(i + 1, j), c = vname(i + 1, j + 1), d = vname(i, j + 1);
            if (quads(j)) text += "  P #A0C0E0 " + a + " " + b + " " + c + " " + d + ";\n";
            else text += "  P #E0A060 " + a + " " + b + " " + c + "; P #60E0A0 " + a + " " + c + " " + d + ";\n";
        }
    return text + "defend;\n";
}

}  // namespace ref
