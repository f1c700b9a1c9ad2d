#include "sr/geometry/vertex_normals.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sr {

Crease::Crease(std::optional<double> degrees) {
    if (!degrees) return;
    if (!(*degrees >= 0 && *degrees <= 180)) throw std::invalid_argument("crease angle must lie in [0, 180] degrees");
    if (*degrees == 180) return;
    none_ = false;
    min_cos_ = std::cos(*degrees * (std::numbers::pi / 180));
}

VertexPolygons::VertexPolygons(const StoredObject& o) {
    first.assign(o.positions.size() + 1, 0);
    for (std::uint32_t v : o.corners) ++first[v + 1];
    for (std::size_t v = 0; v < o.positions.size(); ++v) first[v + 1] += first[v];
    around.resize(o.corners.size());
    BigArray<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t k = 0; k < o.polygon_count(); ++k)
        for (std::uint32_t c = o.starts[k]; c < o.starts[k + 1]; ++c) around[fill[o.corners[c]]++] = k;
}

}  // namespace sr
