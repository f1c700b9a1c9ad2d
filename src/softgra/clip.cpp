#include "clip.h"

namespace sr::softgra {

void clip_near(const std::vector<CamVertex>& in, double near, std::vector<CamVertex>& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        const CamVertex& a = in[i];
        const CamVertex& b = in[(i + 1) % in.size()];
        const bool ia = a.cam.z >= near, ib = b.cam.z >= near;
        if (ia) out.push_back(a);
        if (ia != ib) {
            const CamVertex& inside = ia ? a : b;
            const CamVertex& outside = ia ? b : a;
            const double t = (inside.cam.z - near) / (inside.cam.z - outside.cam.z);
            CamVertex v{inside.cam + t * (outside.cam - inside.cam), inside.attr + t * (outside.attr - inside.attr)};
            v.cam.z = near;
            out.push_back(v);
        }
    }
}

void clip_guard(std::vector<CamVertex>& io, double guard, std::vector<CamVertex>& scratch) {
    for (int plane = 0; plane < 4; ++plane) {
        const int axis = plane / 2;
        const double sign = plane % 2 ? -1.0 : 1.0;
        auto inside_by = [&](const CamVertex& v) { return guard * v.cam.z - sign * v.cam[axis]; };
        scratch.clear();
        for (std::size_t i = 0; i < io.size(); ++i) {
            const CamVertex& a = io[i];
            const CamVertex& b = io[(i + 1) % io.size()];
            const double fa = inside_by(a), fb = inside_by(b);
            if (fa >= 0) scratch.push_back(a);
            if ((fa >= 0) != (fb >= 0)) {
                const CamVertex& inside = fa >= 0 ? a : b;
                const CamVertex& outside = fa >= 0 ? b : a;
                const double fi = fa >= 0 ? fa : fb, fo = fa >= 0 ? fb : fa;
                const double t = fi / (fi - fo);
                CamVertex v{inside.cam + t * (outside.cam - inside.cam), inside.attr + t * (outside.attr - inside.attr)};
                // Exactly on the plane (t is rounded): the corners of the band are exact,
                // so a polygon that covers the whole band is clipped to exactly the band.
                v.cam[axis] = sign * guard * v.cam.z;
                scratch.push_back(v);
            }
        }
        io.swap(scratch);
    }
}

}  // namespace sr::softgra
