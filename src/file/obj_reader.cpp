// Wavefront OBJ, read in one pass over the bytes already in memory (mesh_import.h).
#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include <glm/common.hpp>

#include "sr/file/lexer.h"
#include "sr/file/mesh_import.h"
#include "sr/util/big_array.h"
#include "sr/util/parallel.h"

namespace sr {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// The bytes that end a word, as a table (one load a byte in the reader's inner loop):
/// the blanks, a line end and '#'.
constexpr std::array<bool, 256> kWordEnd = [] {
    std::array<bool, 256> t{};
    for (unsigned char c : {' ', '\t', '\r', '\f', '\v', '\n', '#'}) t[c] = true;
    return t;
}();

/// A face corner's vertex index as written: what stands before its first '/'. False where
/// that is not an integer.
bool corner_index(std::string_view w, long long& index) {
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), index);
    return ec == std::errc() && (end == w.data() + w.size() || *end == '/');
}

/// A cursor over OBJ-like text (OBJ and MTL files): statements are lines, words are
/// separated by blanks, `#` starts a comment.
class Lines {
public:
    Lines(std::string_view text, std::string file, int first_line = 1)
        : text_(text), file_(std::move(file)), line_(first_line) {}

    /// Moves to the next line that holds a statement; false at the end.
    bool next_statement() {
        for (;;) {
            if (started_) {  // past the rest of the current line (memchr: a skipped "vn" line is long)
                const void* end = pos_ < text_.size() ? std::memchr(text_.data() + pos_, '\n', text_.size() - pos_) : nullptr;
                if (!end) return false;
                pos_ = static_cast<std::size_t>(static_cast<const char*>(end) - text_.data());
                ++pos_;
                if (line_ < INT_MAX) ++line_;  // past 2^31 lines, the last (as read_input counts)
                line_start_ = pos_;
            }
            started_ = true;
            skip_blanks();
            if (pos_ >= text_.size()) return false;
            if (text_[pos_] != '\n' && text_[pos_] != '#') return true;
        }
    }

    /// The next word of this line (empty at its end); `at` gets where it starts.
    std::string_view word(std::size_t* at = nullptr) {
        skip_blanks();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !kWordEnd[static_cast<unsigned char>(text_[pos_])]) ++pos_;
        if (at) *at = start;
        return text_.substr(start, pos_ - start);
    }

    /// The rest of the line, trimmed (a material name may hold blanks).
    std::string_view rest() {
        skip_blanks();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '#') ++pos_;
        std::size_t end = pos_;
        while (end > start && blank(text_[end - 1])) --end;
        return text_.substr(start, end - start);
    }

    /// The next word as a finite number, or an InputError at it naming `what`.
    double number(const char* what) {
        std::size_t at = 0;
        const std::string_view w = word(&at);
        double v = 0;
        if (parse_decimal(w, v)) return v;
        if (w.empty()) fail(at, std::string("expected ") + what + ", found the end of the line");
        const double loose = std::strtod(std::string(w).c_str(), nullptr);
        fail(at, std::isnan(loose) || std::isinf(loose)
                     ? std::string(what) + " '" + std::string(w) + "' is not a finite number"
                     : "expected " + std::string(what) + ", found '" + std::string(w) + "'");
    }

    /// A vertex statement's three coordinates.
    glm::dvec3 point() {
        glm::dvec3 p;
        for (int i = 0; i < 3; ++i) p[i] = number("a coordinate");
        return p;
    }

    [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
        std::size_t end = text_.find_first_of("\r\n", line_start_);
        if (end == std::string_view::npos) end = text_.size();
        throw InputError(FileLoc{file_, line_, static_cast<int>(offset - line_start_) + 1}, what,
                         text_.substr(line_start_, end - line_start_));
    }

private:
    void skip_blanks() {
        while (pos_ < text_.size() && blank(text_[pos_])) ++pos_;
    }
    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0, line_start_ = 0;
    int line_;
    bool started_ = false;
};

/// The diffuse colours (`Kd`) of the materials (`newmtl`) of an MTL file.
void read_materials(const InputFile& in, std::unordered_map<std::string, glm::vec3>& out) {
    Lines lines(in.bytes, in.name);
    std::string current;
    while (lines.next_statement()) {
        const std::string_view key = lines.word();
        if (key == "newmtl") {
            current = std::string(lines.rest());
            out.emplace(current, glm::vec3(1.0f));
        } else if (key == "Kd" && !current.empty()) {
            glm::dvec3 c;
            for (int i = 0; i < 3; ++i) c[i] = lines.number("a colour component");
            out[current] = glm::clamp(glm::vec3(c), 0.0f, 1.0f);
        }
    }
}

using Room = ObjReader::Room;

/// The room to reserve for the mesh of a text of `size` bytes, so that its arrays do not
/// grow (each growth copies them): the vertices, faces and face corners of the text
/// counted, or for a long text those of kSamples windows spread evenly over it
/// (`window(offset, n)`: up to n of its bytes from offset on), scaled up to its size with a
/// margin. Short of the truth costs a growth; room beyond it is never touched, so it takes
/// address space only.
template <class Window>
Room estimate_room(std::uint64_t size, Window&& window) {
    constexpr std::size_t kSamples = 64, kWindow = 4096;
    Room r;
    std::size_t sampled = 0;
    auto count = [&](std::string_view part) {
        sampled += part.size();
        Lines lines(part, std::string());
        while (lines.next_statement()) {
            const std::string_view key = lines.word();
            if (key == "v") {
                ++r.vertices;
            } else if (key == "f") {
                ++r.faces;
                while (!lines.word().empty()) ++r.corners;
            }
        }
    };
    if (size <= kSamples * kWindow) {
        const auto all = window(0, static_cast<std::size_t>(size));
        count(all);
        return r;
    }
    for (std::size_t k = 0; k < kSamples; ++k) {
        const auto bytes = window(k * (size - kWindow) / (kSamples - 1), kWindow);
        std::string_view w = bytes;
        if (k > 0) w.remove_prefix(std::min(w.size(), w.find('\n') + 1));  // whole lines only
        const std::size_t last = w.rfind('\n');
        count(w.substr(0, last == std::string_view::npos ? 0 : last + 1));
    }
    // Scaled with a quarter more, and never more than the text could hold: a vertex or a
    // face takes 8 bytes at least ("v 0 0 0\n"), a corner 2 ("1 ").
    const double scale = 1.25 * static_cast<double>(size) / static_cast<double>(std::max<std::size_t>(sampled, 1));
    auto scaled = [&](std::size_t n, std::size_t bytes_each) {
        return static_cast<std::size_t>(std::min<std::uint64_t>(static_cast<std::uint64_t>(static_cast<double>(n) * scale) + 16,
                                                                size / bytes_each + 1));
    };
    return {scaled(r.vertices, 8), scaled(r.faces, 8), scaled(r.corners, 2)};
}

}  // namespace

/// A later part of a run of lines, read apart from the mesh: its vertices, its faces'
/// indices (from 0; one written as a negative index counts back from the part's own
/// vertices and is listed to be moved by those before the part), where its faces end, the
/// materials it switches to, and how many vertices must come before it for every index to
/// name one.
struct ObjReader::Part {
    std::vector<glm::dvec3> positions;
    std::vector<std::int64_t> corners;
    std::vector<std::uint32_t> ends;       ///< face k's corners end at corners[ends[k]]
    std::vector<std::uint32_t> backward;   ///< the corners written as negative indices
    std::vector<std::pair<std::uint32_t, std::string>> materials;  ///< (first face, name)
    std::int64_t need = 0;
    std::string_view text;
    bool whole = false;  ///< read to its end; false: it needs the reader of the whole (a
                         ///< material file, an error, an index too large), from its first line on

    void clear(std::string_view lines) {
        positions.clear();
        corners.clear();
        ends.clear();
        backward.clear();
        materials.clear();
        need = 0;
        text = lines;
        whole = false;
    }
};

/// Reads a later part of a run into `p`; false where it needs the reader of the whole. It
/// reads as read() does, but knows neither how many vertices come before it nor the
/// material files: what it cannot decide it leaves to append() or to read().
bool ObjReader::read_part(Part& p) {
    Lines lines(p.text, std::string());
    try {
        while (lines.next_statement()) {
            const std::string_view key = lines.word();
            if (key == "v") {
                p.positions.push_back(lines.point());
            } else if (key == "f") {
                const std::size_t first = p.corners.size(), backward = p.backward.size();
                const auto here = static_cast<std::int64_t>(p.positions.size());
                for (std::string_view w = lines.word(); !w.empty(); w = lines.word()) {
                    long long index = 0;
                    if (!corner_index(w, index) || index == 0 || index > UINT32_MAX || index < -static_cast<long long>(UINT32_MAX))
                        return false;
                    // Index i > 0 names vertex i - 1: there must be i - here before the part;
                    // i < 0 names here + i of the part's, from before it where negative.
                    const std::int64_t at = index > 0 ? index - 1 : here + index;
                    p.need = std::max<std::int64_t>(p.need, index > 0 ? index - here : -at);
                    if (index < 0) p.backward.push_back(static_cast<std::uint32_t>(p.corners.size()));
                    p.corners.push_back(at);
                }
                if (p.corners.size() - first < 3) {  // a point or a line: nothing to render
                    p.corners.resize(first);
                    p.backward.resize(backward);
                    continue;
                }
                p.ends.push_back(static_cast<std::uint32_t>(p.corners.size()));
            } else if (key == "usemtl") {
                p.materials.emplace_back(static_cast<std::uint32_t>(p.ends.size()), std::string(lines.rest()));
            } else if (key == "mtllib") {
                return false;
            }
        }
    } catch (...) {  // an error, or memory: the reader of the whole meets it again, in order
        return false;
    }
    return true;
}

ObjReader::ObjReader(std::string name, std::string folder, std::uint64_t max_file_bytes, int threads)
    : name_(std::move(name)), folder_(std::move(folder)), max_file_bytes_(max_file_bytes), threads_(threads) {}

ObjReader::~ObjReader() = default;

void ObjReader::plan(std::uint64_t size, const std::function<std::string(std::uint64_t, std::size_t)>& sample) {
    reserve(estimate_room(size, sample));
}

void ObjReader::reserve(const Room& room) {
    mesh_.positions.reserve(room.vertices);
    mesh_.corners.reserve(room.corners);
    mesh_.starts.reserve(room.faces + 1);
    mesh_.colors.reserve(room.faces);
}

void ObjReader::take(std::string_view text, int first_line) {
    // Parts of 256 KiB at least, cut at line ends, one a thread; the first read into the
    // mesh as the whole is, the later ones apart, at once, then appended in order. From the
    // first part that cannot be appended on, the rest is read as the whole is: its errors
    // are then found in order, at their lines.
    constexpr std::size_t kPartBytes = std::size_t(1) << 18;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads_, 1)), text.size() / kPartBytes);
    if (n <= 1) return read(text, first_line);
    parts_.resize(n - 1);
    std::size_t cut = 0;
    std::vector<std::size_t> starts(n, 0);
    for (std::size_t k = 1; k < n; ++k) {
        const std::size_t at = text.find('\n', std::max(cut, k * text.size() / n));
        cut = at == std::string_view::npos ? text.size() : at + 1;
        starts[k] = cut;
    }
    for (std::size_t k = 1; k < n; ++k)
        parts_[k - 1].clear(text.substr(starts[k], (k + 1 < n ? starts[k + 1] : text.size()) - starts[k]));
    parallel_for(static_cast<int>(n), threads_, [&](int k, int) {
        if (k == 0) read(text.substr(0, starts[1]), first_line);
        else parts_[static_cast<std::size_t>(k - 1)].whole = read_part(parts_[static_cast<std::size_t>(k - 1)]);
    });
    for (std::size_t k = 1; k < n; ++k) {
        if (parts_[k - 1].whole && append(parts_[k - 1])) continue;
        const std::string_view before = text.substr(0, starts[k]);
        const std::size_t line = static_cast<std::size_t>(first_line) + count_line_ends(before);
        return read(text.substr(starts[k]), static_cast<int>(std::min<std::size_t>(line, INT_MAX)));
    }
}

bool ObjReader::append(const Part& p) {
    MeshData& mesh = mesh_;
    const auto base = static_cast<std::int64_t>(mesh.positions.size());
    if (p.need > base) return false;  // an index names no vertex: the whole's reader says which
    // The materials first (a name no material file gave is white, as in read()).
    std::vector<glm::vec3> colours;
    colours.reserve(p.materials.size());
    for (const auto& [face, name] : p.materials) {
        auto it = materials_.find(name);
        colours.push_back(it != materials_.end() ? it->second : glm::vec3(1.0f));
    }
    mesh.positions.insert(mesh.positions.end(), p.positions.begin(), p.positions.end());
    const std::size_t first = mesh.corners.size();
    mesh.corners.resize(first + p.corners.size());
    for (std::size_t c = 0; c < p.corners.size(); ++c) mesh.corners[first + c] = static_cast<std::uint32_t>(p.corners[c]);
    for (std::uint32_t c : p.backward) mesh.corners[first + c] = static_cast<std::uint32_t>(base + p.corners[c]);
    std::size_t next = 0;
    for (std::uint32_t k = 0; k < p.ends.size(); ++k) {
        for (; next < p.materials.size() && p.materials[next].first == k; ++next) color_ = colours[next];
        mesh.starts.push_back(static_cast<std::uint32_t>(first + p.ends[k]));
        mesh.colors.push_back(color_);
    }
    for (; next < p.materials.size(); ++next) color_ = colours[next];
    return true;
}

void ObjReader::read(std::string_view text, int first_line) {
    Lines lines(text, name_, first_line);
    MeshData& mesh = mesh_;
    while (lines.next_statement()) {
        const std::string_view key = lines.word();
        if (key == "v") {
            mesh.positions.push_back(lines.point());
        } else if (key == "f") {
            const std::size_t first = mesh.corners.size();  // the face's indices go straight into the mesh
            for (;;) {
                std::size_t at = 0;
                const std::string_view w = lines.word(&at);
                if (w.empty()) break;
                // The vertex index is what stands before the first '/'.
                long long index = 0;
                const std::size_t count = mesh.positions.size();
                if (!corner_index(w, index)) lines.fail(at, "expected a vertex index, found '" + std::string(w) + "'");
                const long long resolved = index < 0 ? static_cast<long long>(count) + index : index - 1;
                if (index == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
                    lines.fail(at, "vertex index " + std::to_string(index) + " names no vertex (" +
                                       std::to_string(count) + " defined so far)");
                mesh.corners.push_back(static_cast<std::uint32_t>(resolved));
            }
            if (mesh.corners.size() - first < 3) {  // a point or a line: nothing to render
                mesh.corners.resize(first);
                continue;
            }
            mesh.starts.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
            mesh.colors.push_back(color_);
        } else if (key == "usemtl") {
            auto it = materials_.find(std::string(lines.rest()));
            color_ = it != materials_.end() ? it->second : glm::vec3(1.0f);
        } else if (key == "mtllib") {
            // Material files beside the OBJ; one that cannot be read leaves its faces white.
            for (std::string_view name = lines.word(); !name.empty(); name = lines.word()) {
                const std::filesystem::path path = std::filesystem::path(folder_) / std::string(name);
                try {
                    read_materials(read_text_input(path.string(), max_file_bytes_), materials_);
                } catch (const InputError& e) {
                    if (e.loc().line != 1 || e.loc().column != 1) throw;  // a bad material file
                }
            }
        }
        // Other statements (vn, vt, o, g, s, curves, ...) do not change the polygons.
    }
}

MeshData ObjReader::finish() {
    if (mesh_.polygon_count() == 0) throw InputError(FileLoc{name_, 1, 1}, "mesh has no faces of 3 or more vertices");
    return std::move(mesh_);
}

MeshData read_obj(const InputFile& in, std::uint64_t max_file_bytes) {
    ObjReader reader(in.name, in.folder, max_file_bytes);
    reader.reserve(estimate_room(in.bytes.size(), [&](std::uint64_t offset, std::size_t n) {
        return in.bytes.substr(static_cast<std::size_t>(offset), n);
    }));
    reader.take(in.bytes, 1);
    return reader.finish();
}

}  // namespace sr
