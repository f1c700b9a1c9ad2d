// softgra's band lists: each band's list of the drawn polygons that reach into it, in scene
// order. The set-up counts, as it makes each polygon, the bands it reaches (per range of the
// set-up); here those counts become each range's slots in each band's list, and one pass
// writes the lists. The paper's order by top row is made per band as its scan starts
// (band.cpp), in the worker's cache: one wait for the workers here, not one per pass of a
// global sort. Nothing here depends on the thread count.
#include "frame.h"
#include "sr/util/parallel.h"

namespace sr::softgra {

void make_band_lists(Frame& f, const std::vector<Slots>& drawn, std::vector<BandReach> reach) {
    const Grid& g = f.grid;
    const int bands = band_count(g);
    const std::size_t nb = static_cast<std::size_t>(bands);
    // Each band's size, then range by range in order each range's first slot in each band
    // it reaches (in place of its count, from the band's start).
    std::vector<std::size_t> at(nb + 1, 0);
    for (const BandReach& r : reach)
        for (std::size_t j = 0; j < r.count.size(); ++j) at[static_cast<std::size_t>(r.first) + j] += r.count[j];
    f.band_start.assign(nb + 1, 0);
    for (std::size_t b = 0; b < nb; ++b) f.band_start[b + 1] = f.band_start[b] + at[b];
    std::fill(at.begin(), at.end(), 0);
    for (BandReach& r : reach) {
        for (std::size_t j = 0; j < r.count.size(); ++j) {
            const std::size_t b = static_cast<std::size_t>(r.first) + j, n = r.count[j];
            r.count[j] = static_cast<std::uint32_t>(at[b]);  // fewer than 2^31 polygons are drawn
            at[b] += n;
        }
    }
    const std::size_t entries = f.band_start[nb];
    f.band_items.resize(entries);
    // A small scene's lists take a few milliseconds: on the calling thread, where a worker
    // that has lost its core cannot hold them up (as the set-up's join).
    const int threads = entries < kAloneBelow ? 1 : f.opt.threads;
    parallel_for(static_cast<int>(drawn.size()), threads, [&](int k, int) {
        BandReach& r = reach[static_cast<std::size_t>(k)];
        for (std::uint32_t i = drawn[k].begin; i < drawn[k].begin + drawn[k].count; ++i) {
            const BandSpan span = band_span(g, f.screen[i], f.opt.wireframe, bands);
            for (int b = span.first; b <= span.last; ++b)
                f.band_items[f.band_start[b] + r.count[static_cast<std::size_t>(b - r.first)]++] = i;
        }
    });
}

}  // namespace sr::softgra
