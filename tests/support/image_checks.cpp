#include "support/image_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <glm/common.hpp>

#include "sr/app/image_file.h"

namespace ref {

double max_channel_diff(const dvec3& a, const dvec3& b) {
    const dvec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

int bad_pixels(const sr::Image& img) {
    int bad = 0;
    for (const glm::vec3& p : img.pixels)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(p[c]) || p[c] < 0 || p[c] > 1) {
                ++bad;
                break;
            }
    return bad;
}

double image_diff(const sr::Image& a, const sr::Image& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) d = std::max(d, max_channel_diff(a.pixels[i], b.pixels[i]));
    return d;
}

bool identical(const sr::Image& a, const sr::Image& b) {
    // Byte for byte, not ==: a zero's sign counts, as its doc says (and a NaN equals itself).
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(a.pixels[0])) == 0;
}

void dump(const std::string& name, const sr::Image& img) {
    const char* dir = std::getenv("SR_TEST_DUMP");
    if (dir && *dir) sr::write_image(std::string(dir) + "/" + name + ".png", img, sr::WriteOptions{});
}

void report_pixel(const sr::Image& img, int x, int y, const dvec3& want, const std::string& what) {
    const glm::vec3 got = img.at(x, y);
    ADD_FAILURE() << what << (what.empty() ? "" : " ") << "pixel " << x << "," << y << " got " << got.r << " "
                  << got.g << " " << got.b << " want " << want.r << " " << want.g << " " << want.b;
}

CentreCheck compare_centres(const sr::Image& img, const Mesh& m, const Params& s, bool shadows, double tol,
                            const std::string& what, int report) {
    const View v(s, img.width, img.height);
    return compare_centres_with(
        img, m, s, shadows, tol,
        [&](int x, int y, const Hit&) { return ray_sample(m, s, v, x + 0.5, y + 0.5, shadows); }, what, report);
}

}  // namespace ref
