// softgra's polygon order: the drawn polygons sorted by top row, ties in scene order (the
// paper's sorted polygon list), as a counting sort — rows are small integers — whose ranges
// are placed in parallel, each into its own slots; then each band's list of the polygons
// that reach into it, in that order. Nothing here depends on the thread count.
#include <algorithm>

#include "frame.h"
#include "sr/util/parallel.h"

namespace sr::softgra {

void make_band_lists(Frame& f, const std::vector<Slots>& drawn) {
    const Grid& g = f.grid;
    // A small sort takes a few milliseconds: on the calling thread, where a worker that has
    // lost its core cannot hold it up (as the set-up's join).
    std::uint64_t polygons = 0;
    for (const Slots& s : drawn) polygons += s.count;
    const int threads = polygons < kAloneBelow ? 1 : f.opt.threads;
    const std::size_t rows = static_cast<std::size_t>(g.sh) + 1, np = drawn.size();

    // The ranges in a few groups of consecutive ones (a few per thread, for balance): a
    // stable counting sort gives the same order for any grouping, and a histogram per group
    // rather than per range keeps the counts small (a range per copy would be 400 rows of
    // 2,305 counters at 1M polygons: megabytes zeroed for nothing).
    const std::size_t groups = std::min<std::size_t>(np, 4 * static_cast<std::size_t>(threads));
    auto each_drawn = [&](std::size_t k, auto&& fn) {
        for (std::size_t j = k * np / groups; j < (k + 1) * np / groups; ++j)
            for (std::uint32_t i = drawn[j].begin; i < drawn[j].begin + drawn[j].count; ++i) fn(i);
    };
    // at[k · rows + r]: where group k's first polygon of top row r goes in `order` (fewer
    // than 2^31 polygons are drawn).
    std::vector<std::uint32_t> at(groups * rows, 0);
    parallel_for(static_cast<int>(groups), threads, [&](int k, int) {
        each_drawn(k, [&](std::uint32_t i) { ++at[k * rows + static_cast<std::size_t>(f.screen[i].top)]; });
    });
    std::uint32_t total = 0;
    std::vector<std::uint32_t> row_first(rows + 1);  // where the polygons of top row r start in `order`
    for (std::size_t r = 0; r < rows; ++r) {
        row_first[r] = total;
        for (std::size_t k = 0; k < groups; ++k) {
            const std::uint32_t n = at[k * rows + r];
            at[k * rows + r] = total;
            total += n;
        }
    }
    row_first[rows] = total;
    // Each entry's bottom row beside it, so the passes below read in order rather than
    // each polygon through its index (at 1M, random reads all over 30 MB).
    BigArray<std::uint32_t> order(total);
    BigArray<std::int32_t> bottom(total);
    parallel_for(static_cast<int>(groups), threads, [&](int k, int) {
        each_drawn(k, [&](std::uint32_t i) {
            const ScreenPolygon& sp = f.screen[i];
            const std::uint32_t at_row = at[k * rows + static_cast<std::size_t>(sp.top)]++;
            order[at_row] = i;
            bottom[at_row] = sp.bottom;
        });
    });
    at = {};

    // Bands: kBandRows pixel rows of the window each.
    const int bands = (g.win.height() + kBandRows - 1) / kBandRows;
    const int band_rows = kBandRows * g.ss;
    // The bands entries [first, end) of `order` reach into: fn(i, b) for each.
    auto each_band = [&](std::size_t first, std::size_t end, auto&& fn) {
        std::size_t top = static_cast<std::size_t>(
            std::upper_bound(row_first.begin(), row_first.end(), static_cast<std::uint32_t>(first)) - row_first.begin() - 1);
        for (std::size_t i = first; i < end; ++i) {
            while (row_first[top + 1] <= i) ++top;
            const int last_row = bottom[i] - 1 + (f.opt.wireframe ? g.ss : 0);
            if (last_row < g.sy0) continue;  // wholly above the window
            const int b0 = std::max(0, static_cast<int>(top) - g.sy0) / band_rows, b1 = (last_row - g.sy0) / band_rows;
            for (int b = b0; b <= std::min(b1, bands - 1); ++b) fn(i, b);
        }
    };
    constexpr std::size_t kChunk = 16384;
    const std::size_t chunks = (total + kChunk - 1) / kChunk;
    // slot[k · bands + b]: where chunk k's first entry in band b goes.
    std::vector<std::size_t> slot(chunks * static_cast<std::size_t>(bands), 0);
    parallel_chunks(total, kChunk, threads, [&](std::size_t first, std::size_t end, int k, int) {
        each_band(first, end, [&](std::size_t, int b) { ++slot[k * bands + b]; });
    });
    f.band_start.assign(static_cast<std::size_t>(bands) + 1, 0);
    std::size_t entries = 0;
    for (int b = 0; b < bands; ++b) {
        f.band_start[b] = entries;
        for (std::size_t k = 0; k < chunks; ++k) {
            const std::size_t m = slot[k * bands + b];
            slot[k * bands + b] = entries;
            entries += m;
        }
    }
    f.band_start[bands] = entries;
    f.band_items.resize(entries);
    parallel_chunks(total, kChunk, threads, [&](std::size_t first, std::size_t end, int k, int) {
        each_band(first, end, [&](std::size_t i, int b) { f.band_items[slot[k * bands + b]++] = order[i]; });
    });
}

}  // namespace sr::softgra
