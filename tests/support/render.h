#pragma once
/// Rendering a reference scene (ref::Mesh + ref::Params, reference.h) with either renderer,
/// in process, through the same parser and flattening the programs use.
#include <vector>

#include <gtest/gtest.h>

#include "sr/raca/raycast.h"
#include "sr/softgra/scanline.h"
#include "sr/util/fp_flags.h"
#include "support/reference.h"
#include "support/test_support.h"

namespace ref {

/// Runs a render and fails the test if it made a NaN or an infinity anywhere (not only in
/// its output): floating-point exception flags, on every thread (sr/util/fp_flags.h).
template <class Fn>
sr::Image no_fp_exceptions(Fn&& render) {
    sr::Image img;
    const int fp = sr::watch_fp([&] { img = render(); });
    if (fp != 0)
        ADD_FAILURE() << "floating-point exceptions raised:" << ((fp & FE_INVALID) ? " invalid (NaN)" : "")
                      << ((fp & FE_DIVBYZERO) ? " divide-by-zero" : "") << ((fp & FE_OVERFLOW) ? " overflow" : "");
    return img;
}

/// softgra on mesh `m` seen with `s`; both mapped p -> p·scale + t first.
sr::Image softgra(const Mesh& m, const Params& s, int w, int h, sr::softgra::Options o,
                  sr::softgra::Counts* counts = nullptr, dvec3 t = dvec3(0), double scale = 1);

/// softgra's options with shading `sh`, `supersample`² samples a pixel and `threads` workers.
sr::softgra::Options soft_opts(sr::softgra::Shading sh, int supersample = 1, int threads = 1);

/// raca on mesh `m` seen with `s`; both mapped p -> p·scale + t first.
sr::Image raca(const Mesh& m, const Params& s, int w, int h, sr::raca::Options o, sr::raca::Counts* counts = nullptr,
               dvec3 t = dvec3(0), double scale = 1, std::vector<int>* depth_map = nullptr);

/// raca's options with antialiasing `aa`, shadows or not, `threads` workers, structure `accel`.
sr::raca::Options raca_opts(sr::raca::Antialias aa, bool shadows = true, int threads = 1,
                            sr::raca::Accel accel = sr::raca::Accel::Bvh);

}  // namespace ref
