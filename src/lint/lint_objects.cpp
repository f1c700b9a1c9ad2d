// All of it: every object-file check over every definition, and the diagnostics' order and
// form.
#include <algorithm>

#include "checks.h"

namespace sr::lint {

std::string format(const Diagnostic& d) {
    return d.loc.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           (d.kind == Diagnostic::Kind::Warning ? ": warning: " : ": note: ") + d.what;
}

void sort_diagnostics(std::vector<Diagnostic>& ds, const std::vector<std::string>& files) {
    auto rank = [&](const std::string& f) {
        return static_cast<std::size_t>(std::find(files.begin(), files.end(), f) - files.begin());
    };
    std::stable_sort(ds.begin(), ds.end(), [&](const Diagnostic& a, const Diagnostic& b) {
        const std::size_t ra = rank(a.loc.file), rb = rank(b.loc.file);
        if (ra != rb) return ra < rb;
        if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
        return a.loc.column < b.loc.column;
    });
}

std::vector<Diagnostic> lint_objects(const RecordingLibrary& rec, const Thresholds& t) {
    std::vector<Diagnostic> out;
    const ObjectLibrary& lib = rec.library();
    const auto& defs = lib.definitions();
    for (std::size_t di = 0; di < defs.size(); ++di) {
        const Definition& d = defs[di];
        std::vector<char> draws(d.polygon_count(), 0);
        for (std::size_t p = 0; p < d.polygon_count(); ++p) {
            check_repeated_vertices(d, p, rec.raw()[di][p], out);
            const PolygonShape s = measure(d, p, t);
            check_zero_area(d, p, s, out);
            check_sliver(d, p, s, t, out);
            check_non_planar(d, p, s, t, out);
            check_concave(d, p, s, t, out);
            check_large_coordinates(d, p, s, t, out);
            draws[p] = !s.zero_area;
        }
        check_winding(d, draws, out);
        check_t_junctions(d, draws, t, out);
        for (std::size_t c = 0; c < d.calls.size(); ++c) check_mirrored_call(lib, d, c, out);
    }
    check_large_placements(lib, t, out);
    sort_diagnostics(out, rec.files());
    return out;
}

}  // namespace sr::lint
