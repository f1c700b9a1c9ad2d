#include "sr/softgra/scanline.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "frame.h"
#include "sr/util/parallel.h"
#include "sr/util/progress.h"

namespace sr::softgra {

Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts) {
    if (opt.threads < 1) throw std::invalid_argument("softgra::render: threads must be at least 1");
    if (opt.supersample < 1 || opt.supersample > 16) throw std::invalid_argument("softgra::render: supersample must be 1..16");
    if (width < 1 || height < 1) throw std::invalid_argument("softgra::render: the image must have pixels");
    const auto t0 = std::chrono::steady_clock::now();
    Frame f(scene, user, width, height, opt);
    Counts c;
    set_up(f, c);
    const auto t1 = std::chrono::steady_clock::now();
    const int bands = band_count(f.grid);
    // Every pixel row is written by its band (the background where nothing covers it): the
    // image is not filled first, on one thread, in fresh pages.
    Image img = Image::unfilled(f.grid.win.width(), f.grid.win.height());
    std::vector<BandScratch> scratch(static_cast<std::size_t>(std::min(opt.threads, bands)));
    // Room for the fullest band's edges (most polygons have at most four) and active list at
    // once: growing them band by band would copy them into fresh pages several times over.
    // Only what a band uses is touched: it drops the edges of the polygons that have left.
    std::size_t fullest = 0;
    for (int b = 0; b < bands; ++b) fullest = std::max(fullest, f.band_start[b + 1] - f.band_start[b]);
    for (BandScratch& sc : scratch) {
        sc.edges.reserve(4 * fullest);
        sc.active.reserve(fullest);
        sc.order.reserve(fullest);
        sc.keys.reserve(fullest);
    }
    Progress progress("softgra", static_cast<std::uint64_t>(bands), opt.progress);
    parallel_for(bands, opt.threads, [&](int band, int worker) {
        scan_band(f, band, scratch[worker], img);
        progress.advance();
    });
    const auto t2 = std::chrono::steady_clock::now();
    if (counts) {
        for (const BandScratch& sc : scratch) c += sc.counts;
        c.prepare_seconds = std::chrono::duration<double>(t1 - t0).count() - c.sort_seconds;
        c.scan_seconds = std::chrono::duration<double>(t2 - t1).count();
        *counts = c;
    }
    return img;
}

void report(const Counts& c, Stats& s) {
    c.work.report(kCountKeys, s);
    s.set_seconds("softgra.time.prepare", c.prepare_seconds);
    s.set_seconds("softgra.time.sort", c.sort_seconds);
    s.set_seconds("softgra.time.scan", c.scan_seconds);
    c.shade.report(kShadeKeys, s);
}

}  // namespace sr::softgra
