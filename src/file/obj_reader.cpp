// Wavefront OBJ, read in one pass over the bytes already in memory (mesh_import.h).
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unordered_map>

#include <glm/common.hpp>

#include "sr/file/lexer.h"
#include "sr/file/mesh_import.h"

namespace sr {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// A cursor over OBJ-like text (OBJ and MTL files): statements are lines, words are
/// separated by blanks, `#` starts a comment.
class Lines {
public:
    Lines(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

    /// Moves to the next line that holds a statement; false at the end.
    bool next_statement() {
        for (;;) {
            if (started_) {  // past the rest of the current line
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
                if (pos_ >= text_.size()) return false;
                ++pos_;
                ++line_;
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
        while (pos_ < text_.size() && !blank(text_[pos_]) && text_[pos_] != '\n' && text_[pos_] != '#') ++pos_;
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
    int line_ = 1;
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

}  // namespace

MeshData read_obj(const InputFile& in, std::uint64_t max_file_bytes) {
    MeshData mesh;
    Lines lines(in.bytes, in.name);
    std::unordered_map<std::string, glm::vec3> materials;
    glm::vec3 color(1.0f);
    std::vector<std::uint32_t> face;
    while (lines.next_statement()) {
        const std::string_view key = lines.word();
        if (key == "v") {
            glm::dvec3 p;
            for (int i = 0; i < 3; ++i) p[i] = lines.number("a coordinate");
            mesh.positions.push_back(p);
        } else if (key == "f") {
            face.clear();
            for (;;) {
                std::size_t at = 0;
                const std::string_view w = lines.word(&at);
                if (w.empty()) break;
                // The vertex index is what stands before the first '/'.
                long long index = 0;
                const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), index);
                const std::size_t count = mesh.positions.size();
                if (ec != std::errc() || (end != w.data() + w.size() && *end != '/'))
                    lines.fail(at, "expected a vertex index, found '" + std::string(w) + "'");
                const long long resolved = index < 0 ? static_cast<long long>(count) + index : index - 1;
                if (index == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
                    lines.fail(at, "vertex index " + std::to_string(index) + " names no vertex (" +
                                       std::to_string(count) + " defined so far)");
                face.push_back(static_cast<std::uint32_t>(resolved));
            }
            if (face.size() < 3) continue;  // a point or a line: nothing to render
            mesh.corners.insert(mesh.corners.end(), face.begin(), face.end());
            mesh.starts.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
            mesh.colors.push_back(color);
        } else if (key == "usemtl") {
            auto it = materials.find(std::string(lines.rest()));
            color = it != materials.end() ? it->second : glm::vec3(1.0f);
        } else if (key == "mtllib") {
            // Material files beside the OBJ; one that cannot be read leaves its faces white.
            for (std::string_view name = lines.word(); !name.empty(); name = lines.word()) {
                const std::filesystem::path path = std::filesystem::path(in.folder) / std::string(name);
                try {
                    read_materials(read_text_input(path.string(), max_file_bytes), materials);
                } catch (const InputError& e) {
                    if (e.loc().line != 1 || e.loc().column != 1) throw;  // a bad material file
                }
            }
        }
        // Other statements (vn, vt, o, g, s, curves, ...) do not change the polygons.
    }
    if (mesh.polygon_count() == 0) throw InputError(FileLoc{in.name, 1, 1}, "mesh has no faces of 3 or more vertices");
    return mesh;
}

}  // namespace sr
