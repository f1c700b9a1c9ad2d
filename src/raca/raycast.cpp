#include "sr/raca/raycast.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/geometry/flatten.h"
#include "sr/util/parallel.h"
#include "sr/util/progress.h"
#include "sr/geometry/interpolate.h"

namespace sr::raca {

namespace {

struct alignas(64) Worker {  // a cache line of its own: no false sharing of the counters
    Counts counts;
    std::unordered_map<std::uint64_t, glm::vec3> cache;  // sub-pixel samples of one row
};

class Caster {
public:
    Caster(const Scene& s, const UserSettings& u, int w, int h, const Options& o)
        : scene_(s), user_(u), opt_(o), cam_(u, w, h), lighting_(u), tracer_(s, o.accel), win_(o.window.or_whole(w, h)) {
        const Sphere& world = s.nodes[0].sphere;
        scene_size_ = world.radius + glm::length(world.center - u.eye);
        // The whole scene one convex solid (or flat): nothing in it can shadow its outside.
        convex_ = convex(0, static_cast<std::uint32_t>(s.polygons.size()), s.positions.size(),
                         [&](std::size_t i) -> const glm::dvec3& { return s.positions[i]; }, 1e-9 * world.radius, 1e8);
        if (opt_.shadows && !convex_) find_unoccludable(world.radius);
    }

    /// The colour seen along the ray through image point (x, y).
    glm::vec3 sample(double x, double y, Counts& c) const {
        ++c.primary_rays;
        const Ray ray = cam_.ray(x, y);
        const Hit hit = tracer_.nearest(ray, 0.0, c.trace);
        if (hit.polygon < 0) return user_.background;
        const Polygon& p = scene_.polygons[static_cast<std::size_t>(hit.polygon)];
        const glm::dvec3 point = ray.origin + hit.t * ray.direction;
        // Two-sided lighting: the normal turned toward the eye.
        const double side = glm::dot(p.normal, ray.direction) < 0 ? 1.0 : -1.0;
        const glm::dvec3 n = side * (opt_.smooth ? interpolated_normal(scene_, p, point) : p.normal);
        const glm::dvec3 v = glm::normalize(-ray.direction);
        // A convex scene cannot shadow the outside of itself: a point on its front side,
        // lit from in front of its polygon's plane, sees the light past every other plane
        // too. (Its inside, seen from an eye within, can be shadowed: rays are cast there.)
        if (!opt_.shadows || lighting_.lights.empty() || (convex_ && side > 0))
            return illuminate(lighting_, point, n, v, p.color, NoShadows{}, c.shade);
        // Shadow rays start a little off the surface, on the lit side, by an amount that
        // grows with the point's magnitude (its rounding error) and the scene's size.
        const double mag = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z)});
        const double offset = 1e-9 * scene_size_ + 1024 * std::numeric_limits<double>::epsilon() * mag;
        const glm::dvec3 origin = point + offset * n;
        auto shadow = [&](std::size_t i, const glm::dvec3&) {
            const Light& light = lighting_.lights[i];
            if (side > 0 && !unoccludable_.empty() && unoccludable_[i * scene_.nodes.size() + p.node]) {
                ++c.shadow_rays_unoccludable;
                return 1.0;
            }
            ++c.shadow_rays;
            // The segment to the light, stopping just short of it (a light on a surface
            // is not shadowed by that surface).
            const Ray sray{origin, light.position - origin};
            if (tracer_.blocked(sray, 0.0, 1.0 - 1e-9, hit.polygon, c.trace)) {
                ++c.shadow_rays_blocked;
                return user_.shadow;
            }
            return 1.0;
        };
        glm::vec3 col = illuminate(lighting_, point, n, v, p.color, shadow, c.shade);
        return col;
    }

    Image run(Counts* out, std::vector<int>* depth_map) {
        const int threads = opt_.threads;
        std::vector<Worker> workers(static_cast<std::size_t>(std::max(1, threads)));
        // Window-relative indices i, j; image-plane positions x0 + i, y0 + j of the full image.
        const int w = win_.width(), h = win_.height(), x0 = win_.x0, y0 = win_.y0;
        Image img(w, h);
        if (depth_map) depth_map->assign(static_cast<std::size_t>(w) * h, 0);
        if (opt_.aa == Antialias::None || opt_.aa == Antialias::Grid) {
            // One ray per stratum centre: n = 1 is the pixel centre.
            const int n = opt_.aa == Antialias::None ? 1 : std::max(1, opt_.samples);
            const float norm = 1.0f / static_cast<float>(n * n);
            Progress progress("raca", static_cast<std::uint64_t>(h), opt_.progress);
            parallel_for(h, threads, [&](int j, int wk) {
                for (int i = 0; i < w; ++i) {
                    glm::vec3 sum(0.0f);
                    for (int b = 0; b < n; ++b)
                        for (int a = 0; a < n; ++a)
                            sum += sample(x0 + i + (a + 0.5) / n, y0 + j + (b + 0.5) / n, workers[wk].counts);
                    img.at(i, j) = sum * norm;
                }
                progress.advance();
            });
        } else {
            // Paper §5: one ray through each of the (w+1)×(h+1) pixel corners, computed once.
            Progress progress("raca", static_cast<std::uint64_t>(2 * h + 1), opt_.progress);
            const int cw = w + 1;
            std::vector<glm::vec3> corners(static_cast<std::size_t>(cw) * (h + 1));
            parallel_for(h + 1, threads, [&](int j, int wk) {
                for (int i = 0; i <= w; ++i)
                    corners[static_cast<std::size_t>(j) * cw + i] = sample(x0 + i, y0 + j, workers[wk].counts);
                progress.advance();
            });
            parallel_for(h, threads, [&](int j, int wk) {
                Worker& wr = workers[wk];
                wr.cache.clear();
                for (int i = 0; i < w; ++i) {
                    const std::size_t c = static_cast<std::size_t>(j) * cw + i;
                    const glm::vec3 c00 = corners[c], c10 = corners[c + 1], c01 = corners[c + cw], c11 = corners[c + cw + 1];
                    int reached = 0;
                    if (opt_.aa == Antialias::Corners) {
                        img.at(i, j) = (c00 + c10 + c01 + c11) * 0.25f;
                    } else {
                        img.at(i, j) = refine(x0 + i, y0 + j, 1u << opt_.depth, 0, c00, c10, c01, c11, 0, reached, wr);
                        if (reached > 0) ++wr.counts.pixels_subdivided;
                    }
                    if (depth_map) (*depth_map)[static_cast<std::size_t>(j) * w + i] = reached;
                }
                progress.advance();
            });
        }
        if (out) {
            *out = {};
            for (const Worker& wr : workers) {
                out->primary_rays += wr.counts.primary_rays;
                out->shadow_rays += wr.counts.shadow_rays;
                out->shadow_rays_blocked += wr.counts.shadow_rays_blocked;
                out->shadow_rays_unoccludable += wr.counts.shadow_rays_unoccludable;
                out->pixels_subdivided += wr.counts.pixels_subdivided;
                out->trace.add(wr.counts.trace);
                out->shade.add(wr.counts.shade);
            }
            out->shadow_rays_skipped = out->shade.evaluations * lighting_.lights.size() - out->shadow_rays;
            if (!opt_.shadows) out->shadow_rays_skipped = 0;
            out->convex_scene = convex_;
            out->unoccludable_pairs = static_cast<std::uint64_t>(std::count(unoccludable_.begin(), unoccludable_.end(), 1));
        }
        return img;
    }

private:
    static float spread(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
        const glm::vec3 hi = glm::max(glm::max(a, b), glm::max(c, d)), lo = glm::min(glm::min(a, b), glm::min(c, d));
        return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }

    /// A sample at fine-grid point (X, Y) of pixel row y, fine grid of `n` steps per pixel:
    /// computed once per row and shared by the neighbouring sub-pixels and pixels.
    glm::vec3 fine_sample(int x, int y, unsigned n, unsigned fx, unsigned fy, Worker& wr) const {
        // Column (< 2^31 · 2^8) times the n + 1 row positions, plus the row: unique in 64 bits.
        const std::uint64_t key = (static_cast<std::uint64_t>(x) * n + fx) * (n + 1) + fy;
        auto it = wr.cache.find(key);
        if (it != wr.cache.end()) return it->second;
        const glm::vec3 v = sample(x + static_cast<double>(fx) / n, y + static_cast<double>(fy) / n, wr.counts);
        wr.cache.emplace(key, v);
        return v;
    }

    /// The value of the square at fine-grid offset (fx, fy) of side `side` fine steps, with
    /// corner values c00 c10 c01 c11. Where the corners agree, their mean; else (paper §5) split it
    /// into 4 and take the mean of 8 values: the 4 corners and the 4 sub-squares' values.
    glm::vec3 refine(int x, int y, unsigned n, unsigned fx, const glm::vec3& c00, const glm::vec3& c10,
                     const glm::vec3& c01, const glm::vec3& c11, int level, int& reached, Worker& wr,
                     unsigned fy = 0, unsigned side = 0) const {
        if (side == 0) side = n;
        if (level >= opt_.depth || spread(c00, c10, c01, c11) <= opt_.threshold)
            return (c00 + c10 + c01 + c11) * 0.25f;
        reached = std::max(reached, level + 1);
        const unsigned h = side / 2;
        const glm::vec3 top = fine_sample(x, y, n, fx + h, fy, wr);
        const glm::vec3 bottom = fine_sample(x, y, n, fx + h, fy + side, wr);
        const glm::vec3 left = fine_sample(x, y, n, fx, fy + h, wr);
        const glm::vec3 right = fine_sample(x, y, n, fx + side, fy + h, wr);
        const glm::vec3 centre = fine_sample(x, y, n, fx + h, fy + h, wr);
        const glm::vec3 s00 = refine(x, y, n, fx, c00, top, left, centre, level + 1, reached, wr, fy, h);
        const glm::vec3 s10 = refine(x, y, n, fx + h, top, c10, centre, right, level + 1, reached, wr, fy, h);
        const glm::vec3 s01 = refine(x, y, n, fx, left, centre, c01, bottom, level + 1, reached, wr, fy + h, h);
        const glm::vec3 s11 = refine(x, y, n, fx + h, centre, right, bottom, c11, level + 1, reached, wr, fy + h, h);
        return (c00 + c10 + c01 + c11 + s00 + s10 + s01 + s11) * 0.125f;
    }

    const Scene& scene_;
    const UserSettings& user_;
    Options opt_;
    Camera cam_;
    Lighting lighting_;
    Tracer tracer_;
    PixelWindow win_;
    double scene_size_;
    bool convex_ = false;
    /// [light · nodes + node]: 1 where no polygon can lie between that light and a point on
    /// that placed object's front side (empty: not computed).
    std::vector<std::uint8_t> unoccludable_;

    /// The convex hull of a light and a ball: where the segment from the light to any
    /// point of the ball lies. Its distance to a point is worked out in the plane through
    /// the light, the ball's centre and the point: the hull is the ball and the cone from
    /// the light tangent to it.
    struct Shadowed {
        glm::dvec3 light, axis;  // axis: unit, from the light to the ball's centre
        double d, r, tan_a = 0, x_t = 0, y_t = 0, slack;  // (x_t, y_t): the tangent point
        glm::dvec3 centre;
        Shadowed(const glm::dvec3& l, const Sphere& ball) : light(l), r(ball.radius), centre(ball.center) {
            d = glm::length(centre - light);
            axis = d > 0 ? (centre - light) / d : glm::dvec3(0.0);
            if (d > r) {
                const double l_t = std::sqrt(d * d - r * r);
                x_t = l_t * l_t / d;
                y_t = l_t * r / d;
                tan_a = y_t / x_t;
            }
            slack = 1e-9 * (d + r);
        }
        double distance(const glm::dvec3& q) const {
            const double to_ball = std::max(0.0, glm::length(q - centre) - r);
            if (!(d > r)) return to_ball;  // the light within the ball: the hull is the ball
            const glm::dvec3 lq = q - light;
            const double x = glm::dot(lq, axis), y = glm::length(lq - x * axis);
            if (x >= 0 && x <= x_t && y <= x * tan_a) return 0;  // inside the cone
            // Else the nearest of the ball and the cone's side, the segment (0,0)-(x_t,y_t).
            const double t = std::clamp((x * x_t + y * y_t) / (x_t * x_t + y_t * y_t), 0.0, 1.0);
            return std::min(to_ball, std::hypot(x - t * x_t, y - t * y_t));
        }
    };

    /// Whether polygons [first, first + count) are one convex solid or flat sheet: every one
    /// of `n` vertices (`vertex(i)`: their corners) on or behind every polygon's plane,
    /// within `tol`. Checked in O(vertices) when every vertex lies in the first polygon's
    /// plane (a floor of any size), else only where it is cheap (polygons × vertices ≤
    /// max_pairs).
    template <class Vertex>
    bool convex(std::uint32_t first, std::uint32_t count, std::size_t n, Vertex&& vertex, double tol,
                double max_pairs) const {
        const auto begin = scene_.polygons.begin() + first, end = begin + count;
        const auto plane = std::find_if(begin, end, [](const Polygon& p) { return !p.degenerate(); });
        if (plane == end) return true;
        bool flat = true;
        for (std::size_t i = 0; i < n && flat; ++i) flat = std::abs(glm::dot(plane->normal, vertex(i)) - plane->offset) <= tol;
        if (flat) return true;
        if (static_cast<double>(count) * static_cast<double>(n) > max_pairs) return false;
        for (auto p = begin; p != end; ++p) {
            if (p->degenerate()) continue;
            for (std::size_t i = 0; i < n; ++i)
                if (glm::dot(p->normal, vertex(i)) - p->offset > tol) return false;
        }
        return true;
    }

    /// convex() of one placed object's own polygons, over their distinct vertices.
    bool polygons_convex(std::uint32_t first, std::uint32_t count, double tol) const {
        std::vector<std::uint32_t> verts;
        for (std::uint32_t i = first; i < first + count; ++i) {
            const Polygon& p = scene_.polygons[i];
            verts.insert(verts.end(), scene_.corners.begin() + p.first, scene_.corners.begin() + p.first + p.count);
        }
        std::sort(verts.begin(), verts.end());
        verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
        return convex(first, count, verts.size(), [&](std::size_t i) -> const glm::dvec3& { return scene_.positions[verts[i]]; },
                      tol, 1e7);
    }

    /// For each light and each placed object whose own polygons are convex: whether any
    /// other object could lie between the light and the object. A point P on the object's
    /// front side, lit from in front of its polygon's plane, sees the light past its own
    /// object (it is convex); and the segment from P to the light lies inside the convex
    /// hull of the light and the object's sphere (Shadowed). If no other object's polygon
    /// sphere meets that hull, no shadow ray from that object to that light
    /// can be blocked. Objects are walked down the sphere tree (a subtree whose sphere misses
    /// the hull is skipped; an object whose sphere meets it has its polygons' spheres
    /// tested), with a budget of sphere tests so that it stays cheap.
    void find_unoccludable(double radius) {
        const std::vector<Node>& nodes = scene_.nodes;
        const std::size_t nn = nodes.size(), nl = lighting_.lights.size();
        if (nl == 0 || nn == 0) return;
        std::vector<Sphere> own(nn);  // each node's own polygons
        std::vector<int> convex(nn, 0);
        std::unordered_map<std::uint32_t, bool> convex_object;  // convexity is affine-invariant: once per definition
        for (std::size_t k = 0; k < nn; ++k) {
            const Node& n = nodes[k];
            if (n.polygon_count == 0) continue;
            // About the corners' box centre, as far as the farthest corner: a ball's own size.
            glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
            auto each_corner = [&](auto&& f) {
                for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
                    const Polygon& p = scene_.polygons[i];
                    for (std::uint32_t c = 0; c < p.count; ++c) f(scene_.corner_position(p, c));
                }
            };
            each_corner([&](const glm::dvec3& v) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            });
            own[k].center = 0.5 * (lo + hi);
            each_corner([&](const glm::dvec3& v) { own[k].radius = std::max(own[k].radius, glm::length(v - own[k].center)); });
            own[k].radius *= 1 + 1e-12;  // the rounding of the lengths
            auto it = convex_object.find(n.object);
            if (it == convex_object.end())
                it = convex_object.emplace(n.object, polygons_convex(n.first_polygon, n.polygon_count, 1e-9 * radius)).first;
            convex[k] = it->second;
        }
        std::uint64_t budget = 50'000'000;  // sphere tests in all (some 0.1 s at most)
        std::vector<std::uint8_t> result(nl * nn, 0);
        std::vector<std::uint32_t> stack;
        for (std::size_t li = 0; li < nl; ++li) {
            const glm::dvec3 light = lighting_.lights[li].position;
            for (std::size_t k = 0; k < nn; ++k) {
                if (!convex[k]) continue;
                const Shadowed hull(light, own[k]);
                auto meets = [&](const Sphere& q) { return hull.distance(q.center) <= q.radius * (1 + 1e-9) + hull.slack; };
                bool clear = true;
                stack.assign(1, 0);
                while (clear && !stack.empty()) {
                    if (budget == 0) return;  // too costly here: cast every shadow ray
                    --budget;
                    const Node& n = nodes[stack.back()];
                    const std::size_t j = stack.back();
                    stack.pop_back();
                    if (!meets(n.sphere)) continue;
                    if (j != k && n.polygon_count > 0 && meets(own[j])) {
                        // The paper's second level: the object's polygons' own spheres.
                        for (std::uint32_t i = n.first_polygon; clear && i < n.first_polygon + n.polygon_count; ++i) {
                            if (budget == 0) return;
                            --budget;
                            const Polygon& q = scene_.polygons[i];
                            if (!q.degenerate() && meets(q.sphere)) clear = false;
                        }
                    }
                    for (std::uint32_t c = 0; c < n.child_count; ++c) stack.push_back(n.first_child + c);
                }
                result[li * nn + k] = clear ? 1 : 0;
            }
        }
        unoccludable_ = std::move(result);
    }
};

}  // namespace

Image render(const Scene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts, std::vector<int>* depth_map) {
    Caster caster(scene, user, width, height, opt);
    return caster.run(counts, depth_map);
}

Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts, std::vector<int>* depth_map) {
    const auto t0 = std::chrono::steady_clock::now();
    const Scene flat = flatten(scene);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Image img = render(flat, user, width, height, opt, counts, depth_map);
    if (counts) {
        counts->degenerate_polygons = flat.degenerate_polygons;
        counts->flatten_seconds = seconds;
    }
    return img;
}

void report(const Counts& c, std::uint64_t polygons, Stats& s) {
    s.set("polygons.degenerate", c.degenerate_polygons);
    s.set_seconds("raca.time.flatten", c.flatten_seconds);
    s.set("raca.rays.primary", c.primary_rays);
    s.set("raca.rays.shadow", c.shadow_rays);
    s.set("raca.rays.shadow_blocked", c.shadow_rays_blocked);
    s.set("raca.rays.shadow_skipped", c.shadow_rays_skipped);
    s.set("raca.rays.shadow_unoccludable", c.shadow_rays_unoccludable);
    s.set("raca.lights.unoccludable_objects", c.unoccludable_pairs);
    s.set("raca.pixels.subdivided", c.pixels_subdivided);
    s.set("raca.scene.convex", c.convex_scene ? 1 : 0);
    s.set("raca.tests.object_sphere", c.trace.object_sphere_tests);
    s.set("raca.tests.polygon_sphere", c.trace.polygon_sphere_tests);
    s.set("raca.tests.box", c.trace.box_tests);
    s.set("raca.tests.polygon", c.trace.polygon_tests);
    // What culling saved against testing every polygon with every ray.
    const std::uint64_t rays = c.primary_rays + c.shadow_rays;
    const std::uint64_t brute = rays * polygons;
    s.set("raca.tests.polygon_saved", brute > c.trace.polygon_tests ? brute - c.trace.polygon_tests : 0);
    s.set("shade.evaluations", c.shade.evaluations);
    s.set("shade.diffuse_terms", c.shade.diffuse);
    s.set("shade.specular_terms", c.shade.specular);
}

}  // namespace sr::raca
