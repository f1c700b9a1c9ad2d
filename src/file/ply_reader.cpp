// Binary PLY (little- or big-endian), read in one pass over the bytes already in memory
// (mesh_import.h). A header this reader does not take (ASCII, colours, no faces, types it
// does not know) goes to Assimp, which reads the rest of PLY.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "sr/file/mesh_import.h"
#include "mesh_errors.h"
#include "vertex_merge.h"

namespace sr {

namespace {

enum class Type { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

std::optional<Type> type_named(std::string_view t) {
    if (t == "char" || t == "int8") return Type::Int8;
    if (t == "uchar" || t == "uint8") return Type::Uint8;
    if (t == "short" || t == "int16") return Type::Int16;
    if (t == "ushort" || t == "uint16") return Type::Uint16;
    if (t == "int" || t == "int32") return Type::Int32;
    if (t == "uint" || t == "uint32") return Type::Uint32;
    if (t == "float" || t == "float32") return Type::Float32;
    if (t == "double" || t == "float64") return Type::Float64;
    return std::nullopt;
}

std::size_t size_of(Type t) {
    switch (t) {
        case Type::Int8: case Type::Uint8: return 1;
        case Type::Int16: case Type::Uint16: return 2;
        case Type::Int32: case Type::Uint32: case Type::Float32: return 4;
        case Type::Float64: return 8;
    }
    return 0;
}

struct Property {
    std::string_view name;
    Type type;                 ///< a list's items
    std::optional<Type> count; ///< a list's count
};

struct Element {
    std::string_view name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

/// A cursor over the body, reading values of the file's byte order.
class Body {
public:
    Body(std::string_view bytes, std::size_t at, bool big) : b_(bytes), at_(at), big_(big) {}
    bool has(std::size_t n) const { return b_.size() - at_ >= n; }
    std::size_t left() const { return b_.size() - at_; }
    void skip(std::size_t n) { at_ += n; }
    /// The value at the cursor (has(size_of(t)) must hold), as a double; integers exactly.
    double number(Type t) {
        unsigned char raw[8];
        const std::size_t n = size_of(t);
        std::memcpy(raw, b_.data() + at_, n);
        at_ += n;
        if (big_ != (std::endian::native == std::endian::big))
            for (std::size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
        switch (t) {
            case Type::Int8: return static_cast<std::int8_t>(raw[0]);
            case Type::Uint8: return raw[0];
            case Type::Int16: return load<std::int16_t>(raw);
            case Type::Uint16: return load<std::uint16_t>(raw);
            case Type::Int32: return load<std::int32_t>(raw);
            case Type::Uint32: return load<std::uint32_t>(raw);
            case Type::Float32: return load<float>(raw);
            case Type::Float64: return load<double>(raw);
        }
        return 0;
    }

private:
    template <class T>
    static T load(const unsigned char* raw) {
        T v;
        std::memcpy(&v, raw, sizeof v);
        return v;
    }
    std::string_view b_;
    std::size_t at_;
    bool big_;
};

bool colour_like(std::string_view name) {
    for (std::string_view w : {"red", "green", "blue", "alpha", "diffuse", "material", "texture"})
        if (name.find(w) != std::string_view::npos) return true;
    return false;
}

/// The header's words, line by line; false where this reader does not take the file.
bool parse_header(std::string_view b, bool& big, std::vector<Element>& elements, std::size_t& body) {
    std::size_t at = 0;
    auto next_line = [&](std::vector<std::string_view>& words) {
        if (at >= b.size()) return false;
        std::size_t end = b.find('\n', at);
        if (end == std::string_view::npos) return false;
        const std::string_view line = b.substr(at, end - at);
        at = end + 1;
        // A line ending "\r\n": Assimp starts the body a byte sooner than "\n" would; its own.
        if (line.find('\r') != std::string_view::npos) return false;
        words.clear();
        for (std::size_t i = 0; i < line.size();) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            const std::size_t s = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
            if (i > s) words.push_back(line.substr(s, i - s));
        }
        return true;
    };
    std::vector<std::string_view> w;
    if (!next_line(w) || w.size() != 1 || w[0] != "ply") return false;
    if (!next_line(w) || w.size() != 3 || w[0] != "format" || w[2] != "1.0") return false;
    if (w[1] == "binary_little_endian") big = false;
    else if (w[1] == "binary_big_endian") big = true;
    else return false;
    while (next_line(w)) {
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header" && w.size() == 1) {
            body = at;
            return true;
        }
        if (w[0] == "element" && w.size() == 3) {
            Element e;
            e.name = w[1];
            for (char c : w[2]) {
                if (c < '0' || c > '9' || e.count > (std::uint64_t(1) << 40)) return false;
                e.count = e.count * 10 + static_cast<std::uint64_t>(c - '0');
            }
            elements.push_back(e);
        } else if (w[0] == "property" && !elements.empty() && w.size() == 3) {
            const std::optional<Type> t = type_named(w[1]);
            if (!t) return false;
            elements.back().properties.push_back({w[2], *t, std::nullopt});
        } else if (w[0] == "property" && !elements.empty() && w.size() == 5 && w[1] == "list") {
            const std::optional<Type> count = type_named(w[2]), item = type_named(w[3]);
            if (!count || !item || *count == Type::Float32 || *count == Type::Float64) return false;
            elements.back().properties.push_back({w[4], *item, count});
        } else {
            return false;
        }
    }
    return false;
}

}  // namespace

bool read_binary_ply(const InputFile& in, MeshData& mesh) {
    const std::string_view b = in.bytes;
    bool big = false;
    std::vector<Element> elements;
    std::size_t body_at = 0;
    mesh_errors::check_ply_header(in);  // ends, and no count beyond the bytes after it
    if (!parse_header(b, big, elements, body_at)) return false;
    // What this reader takes: one vertex element with x, y and z, then one face element with
    // one list of vertex indices; no colours (what Assimp makes of them this reader does not
    // repeat), no `material` element (Assimp's materials) and no `tristrips` (Assimp's
    // faces then); any other element or property skipped.
    const Element *vertex = nullptr, *face = nullptr;
    for (const Element& e : elements) {
        for (const Property& p : e.properties)
            if (colour_like(p.name)) return false;
        if (e.name == "material" || e.name == "tristrips") return false;
        if (e.name == "vertex") {
            if (vertex) return false;
            vertex = &e;
        } else if (e.name == "face") {
            if (face || !vertex) return false;  // faces before vertices: Assimp's error
            face = &e;
        }
    }
    if (!vertex || !face) return false;
    int xyz[3] = {-1, -1, -1};
    for (std::size_t k = 0; k < vertex->properties.size(); ++k) {
        const Property& p = vertex->properties[k];
        constexpr std::string_view kAxes[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a)
            if (p.name == kAxes[a]) {
                if (p.count || xyz[a] >= 0) return false;
                xyz[a] = static_cast<int>(k);
            }
    }
    int list = -1;
    for (std::size_t k = 0; k < face->properties.size(); ++k) {
        const Property& p = face->properties[k];
        if (p.name == "vertex_indices" || p.name == "vertex_index") {
            if (!p.count || list >= 0 || p.type == Type::Float32 || p.type == Type::Float64) return false;
            list = static_cast<int>(k);
        }
    }
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0 || list < 0) return false;

    const FileLoc at{in.name, 1, 1};
    Body body(b, body_at, big);
    auto ends_inside = [&](const Element& e, std::uint64_t i) {
        return InputError(at, "the file ends inside PLY element '" + std::string(e.name) + "': at instance " +
                                  std::to_string(i + 1) + " of " + std::to_string(e.count));
    };
    // Coordinates as floats, as Assimp keeps them (so both readers give the same mesh).
    std::vector<glm::vec3> points;
    std::vector<std::uint32_t> faces_corners, faces_starts{0};
    for (const Element& e : elements) {
        if (&e == vertex) points.reserve(static_cast<std::size_t>(e.count));
        if (&e != vertex && &e != face) {  // skipped: at once where its instances have one size
            std::size_t record = 0;
            bool fixed = true;
            for (const Property& prop : e.properties) {
                fixed = fixed && !prop.count;
                record += size_of(prop.type);
            }
            if (fixed) {
                if (record > 0 && e.count > body.left() / record) throw ends_inside(e, body.left() / record);
                body.skip(static_cast<std::size_t>(e.count) * record);
                continue;
            }
        }
        for (std::uint64_t i = 0; i < e.count; ++i) {
            glm::vec3 p(0.0f);
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& prop = e.properties[k];
                if (!prop.count) {
                    if (!body.has(size_of(prop.type))) throw ends_inside(e, i);
                    const double v = body.number(prop.type);
                    for (int a = 0; a < 3; ++a)
                        if (&e == vertex && static_cast<int>(k) == xyz[a]) p[a] = static_cast<float>(v);
                    continue;
                }
                if (!body.has(size_of(*prop.count))) throw ends_inside(e, i);
                const double n = body.number(*prop.count);
                if (n < 0)
                    throw InputError(at, "PLY element '" + std::string(e.name) + "', instance " + std::to_string(i + 1) +
                                             ": a list of " + std::to_string(static_cast<long long>(n)) + " items");
                if (!body.has(static_cast<std::size_t>(n) * size_of(prop.type))) throw ends_inside(e, i);
                const std::size_t items = static_cast<std::size_t>(n);
                if (&e != face || static_cast<int>(k) != list) {
                    body.skip(items * size_of(prop.type));
                    continue;
                }
                if (faces_corners.size() + items > UINT32_MAX)  // corners are numbered in 32 bits
                    throw InputError(at, "PLY faces with more corners in all than this reader numbers");
                for (std::size_t j = 0; j < items; ++j)
                    faces_corners.push_back(static_cast<std::uint32_t>(static_cast<std::int64_t>(body.number(prop.type))));
                faces_starts.push_back(static_cast<std::uint32_t>(faces_corners.size()));
            }
            if (&e == vertex) points.push_back(p);
        }
    }
    // Every index names a vertex, every vertex a face uses is finite (errors as the
    // Assimp path words them); faces of fewer than 3 corners are points and lines, skipped.
    for (std::size_t f = 0; f + 1 < faces_starts.size(); ++f)
        for (std::uint32_t c = faces_starts[f]; c < faces_starts[f + 1]; ++c) {
            const std::uint32_t v = faces_corners[c];
            if (v >= points.size()) throw mesh_errors::missing_vertex(at, f + 1, v, points.size());
            if (!std::isfinite(points[v].x) || !std::isfinite(points[v].y) || !std::isfinite(points[v].z))
                throw mesh_errors::not_finite(at, f + 1);
        }
    // The vertices some face names (points and lines too), those at the same position one,
    // in the file's order: as Assimp's join and the merge by position after it give them.
    std::vector<char> used(points.size(), 0);
    for (std::uint32_t v : faces_corners) used[v] = 1;
    VertexMerge merge(points.size());
    std::vector<std::uint32_t> index(points.size(), 0);
    for (std::size_t v = 0; v < points.size(); ++v)
        if (used[v]) index[v] = merge.add(points[v]);
    merge.append_to(mesh.positions);
    for (std::size_t f = 0; f + 1 < faces_starts.size(); ++f) {
        if (faces_starts[f + 1] - faces_starts[f] < 3) continue;
        for (std::uint32_t c = faces_starts[f]; c < faces_starts[f + 1]; ++c) mesh.corners.push_back(index[faces_corners[c]]);
        mesh.starts.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
        mesh.colors.push_back(glm::vec3(1.0f));
    }
    if (mesh.polygon_count() == 0) throw NotAMesh(at, "not a mesh: it has no faces of 3 or more vertices");
    return true;
}

}  // namespace sr
