#include "sr/softgra/scanline.h"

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
    const int bands = (f.grid.win.height() + kBandRows - 1) / kBandRows;
    Image img(f.grid.win.width(), f.grid.win.height(), user.background);
    std::vector<BandScratch> scratch(static_cast<std::size_t>(std::min(opt.threads, bands)));
    Progress progress("softgra", static_cast<std::uint64_t>(bands), opt.progress);
    parallel_for(bands, opt.threads, [&](int band, int worker) {
        scan_band(f, band, scratch[worker], img);
        progress.advance();
    });
    const auto t2 = std::chrono::steady_clock::now();
    if (counts) {
        for (const BandScratch& sc : scratch) {
            c.sub_lines += sc.counts.sub_lines;
            c.spans += sc.counts.spans;
            c.samples_tested += sc.counts.samples_tested;
            c.samples_shaded += sc.counts.samples_shaded;
            c.shade.add(sc.counts.shade);
        }
        c.prepare_seconds = std::chrono::duration<double>(t1 - t0).count() - c.sort_seconds;
        c.scan_seconds = std::chrono::duration<double>(t2 - t1).count();
        *counts = c;
    }
    return img;
}

void report(const Counts& c, Stats& s) {
    s.set("softgra.polygons.in", c.polygons_in);
    s.set("softgra.copies.culled", c.copies_culled);
    s.set("polygons.degenerate", c.culled_degenerate);  // of the copies in view
    s.set("softgra.polygons.behind_eye", c.culled_behind);
    s.set("softgra.polygons.outside_view", c.culled_outside);
    s.set("softgra.polygons.clipped", c.clipped);
    s.set("softgra.polygons.drawn", c.drawn);
    s.set("softgra.sub_lines", c.sub_lines);
    s.set("softgra.spans", c.spans);
    s.set("softgra.samples.depth_tested", c.samples_tested);
    s.set("softgra.samples.shaded", c.samples_shaded);
    s.set_seconds("softgra.time.prepare", c.prepare_seconds);
    s.set_seconds("softgra.time.sort", c.sort_seconds);
    s.set_seconds("softgra.time.scan", c.scan_seconds);
    s.set("shade.evaluations", c.shade.evaluations);
    s.set("shade.diffuse_terms", c.shade.diffuse);
    s.set("shade.specular_terms", c.shade.specular);
}

}  // namespace sr::softgra
