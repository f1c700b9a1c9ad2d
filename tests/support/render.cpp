#include "support/render.h"

namespace ref {

sr::Image softgra(const Mesh& m, const Params& s, int w, int h, sr::softgra::Options o, sr::softgra::Counts* counts,
                  dvec3 t, double scale) {
    const sr::PlacedScene scene = srtest::placed_from_text(m.text(t, scale));
    const sr::UserSettings user = srtest::user_from_text(s.text(t, scale));
    return no_fp_exceptions([&] { return sr::softgra::render(scene, user, w, h, o, counts); });
}

sr::softgra::Options soft_opts(sr::softgra::Shading sh, int supersample, int threads) {
    sr::softgra::Options o;
    o.shading = sh;
    o.supersample = supersample;
    o.threads = threads;
    return o;
}

sr::Image raca(const Mesh& m, const Params& s, int w, int h, sr::raca::Options o, sr::raca::Counts* counts, dvec3 t,
               double scale, std::vector<int>* depth_map) {
    // The placed scene, as the program renders it: --accel bvh keeps the copies, spheres flattens.
    const sr::PlacedScene scene = srtest::placed_from_text(m.text(t, scale));
    const sr::UserSettings user = srtest::user_from_text(s.text(t, scale));
    return no_fp_exceptions([&] { return sr::raca::render(scene, user, w, h, o, counts, depth_map); });
}

sr::raca::Options raca_opts(sr::raca::Antialias aa, bool shadows, int threads, sr::raca::Accel accel) {
    sr::raca::Options o;
    o.aa = aa;
    o.shadows = shadows;
    o.threads = threads;
    o.accel = accel;
    return o;
}

}  // namespace ref
