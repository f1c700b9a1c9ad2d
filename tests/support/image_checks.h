#pragma once
/// Image assertions for the renderer tests: pixel differences, bad pixels, bit-identity, and
/// rendered images against the reference ray caster (reference.h) at pixel centres.
#include <string>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "sr/util/image.h"
#include "support/reference.h"

namespace ref {

/// Pixel (x, y) of `img` in double precision.
inline dvec3 px(const sr::Image& img, int x, int y) { return dvec3(img.at(x, y)); }

/// The largest per-channel difference of two colours.
double max_channel_diff(const dvec3& a, const dvec3& b);

/// The number of pixels with a NaN or infinite channel, or one outside [0, 1].
int bad_pixels(const sr::Image& img);

/// Largest per-channel difference of two images of the same size.
double image_diff(const sr::Image& a, const sr::Image& b);

/// Whether two images have the same size and the same bits in every pixel.
bool identical(const sr::Image& a, const sr::Image& b);

/// Writes `img` as PNG into $SR_TEST_DUMP (when set), for looking at what a test renders.
void dump(const std::string& name, const sr::Image& img);

/// Calls f(x, y, hit) for each pixel of a w×h image of `s` whose ray-cast outcome (with or
/// without `shadows`) is clear at its centre (see ref::stable), `hit` being what the
/// centre's ray meets.
template <class F>
void for_each_stable_centre(const Mesh& m, const Params& s, int w, int h, bool shadows, F&& f) {
    const View v(s, w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!stable(m, s, v, x + 0.5, y + 0.5, shadows)) continue;
            f(x, y, trace(m, s.eye, v.dir(x + 0.5, y + 0.5)));
        }
}

/// What comparing an image with an expectation at pixel centres found.
struct CentreCheck {
    int checked = 0;  ///< pixels compared
    int wrong = 0;    ///< of them, those off by more than the tolerance (each a test failure)
};

/// A test failure for pixel (x, y) of `img` that is not `want`; `what` names the image.
void report_pixel(const sr::Image& img, int x, int y, const dvec3& want, const std::string& what);

/// Compares each pixel of `img` whose ray-cast outcome (with or without `shadows`) is clear
/// at its centre with want(x, y, hit): each one off by more than `tol` (max_channel_diff) is
/// a test failure, the first `report` of them shown with their values.
template <class Want>
CentreCheck compare_centres_with(const sr::Image& img, const Mesh& m, const Params& s, bool shadows, double tol,
                                 Want&& want, const std::string& what = "", int report = 10) {
    CentreCheck c;
    for_each_stable_centre(m, s, img.width, img.height, shadows, [&](int x, int y, const Hit& hit) {
        ++c.checked;
        const dvec3 expected = want(x, y, hit);
        if (max_channel_diff(px(img, x, y), expected) <= tol) return;
        if (++c.wrong <= report) report_pixel(img, x, y, expected, what);
    });
    if (c.wrong > report) ADD_FAILURE() << what << ": " << c.wrong - report << " more pixels wrong";
    return c;
}

/// compare_centres_with what the reference ray caster sees at each centre (ray_sample,
/// with or without `shadows`).
CentreCheck compare_centres(const sr::Image& img, const Mesh& m, const Params& s, bool shadows, double tol,
                            const std::string& what = "", int report = 10);

}  // namespace ref
