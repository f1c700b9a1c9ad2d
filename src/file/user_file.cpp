#include "sr/file/user_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/file/lexer.h"
#include "sr/file/mesh_import.h"
#include "sr/file/input.h"
#include "sr/file/parser.h"
#include "sr/util/numerics.h"
#include "sr/util/suggest.h"

namespace sr {

namespace {

/// The keys of a user file.
const std::vector<std::string> kKeys{"eye", "look", "dir", "up", "fov", "size", "light", "ambient", "kd", "ks",
                                     "gloss", "shadow", "background", "crease"};

struct LineReader {
    Lexer& lex;
    Token key;

    Token value(const char* what) {
        Token t = lex.next();
        if (t.kind == TokenKind::Newline || t.kind == TokenKind::End)
            lex.fail(t.pos, quoted(key.text) + " needs " + what);
        return t;
    }
    double number(const char* what) { return lex.number(value(what)); }
    glm::dvec3 vec3() {
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) v[i] = number("3 numbers");
        return v;
    }
    /// A position (eye, look, light): each coordinate within the range the renderers
    /// compute with (they square distances).
    glm::dvec3 position() {
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) {
            Token t = value("3 numbers");
            v[i] = lex.number(t);
            if (std::abs(v[i]) > numerics::kMaxCoordinate) {
                char limit[32];
                std::snprintf(limit, sizeof limit, "%g", numerics::kMaxCoordinate);
                lex.fail(t.pos, quoted(key.text) + " coordinate " + std::string(t.text) + " is beyond " + limit +
                                    ", the largest the renderers compute with");
            }
        }
        return v;
    }
    double at_least_zero(const char* what) {
        Token t = value(what);
        double v = lex.number(t);
        if (v < 0) lex.fail(t.pos, quoted(key.text) + " must not be negative, found " + std::string(t.text));
        return v;
    }
    glm::vec3 color() {
        Token t = value("a colour");
        glm::vec3 c;
        if (t.kind != TokenKind::Word || !parse_color(t.text, c))
            lex.fail(t.pos, "expected a colour (a name or #RRGGBB), found '" + std::string(t.text) + "'" +
                                color_hint(t.text));
        return c;
    }
    bool at_line_end() {
        TokenKind k = lex.peek().kind;
        return k == TokenKind::Newline || k == TokenKind::End;
    }
    void end_of_line() {
        Token t = lex.next();
        if (t.kind != TokenKind::Newline && t.kind != TokenKind::End)
            lex.fail(t.pos, "too many values for '" + std::string(key.text) + "': unexpected '" + std::string(t.text) + "'");
    }
};

/// " (did you mean ...)" for an unknown key: a word other renderers use for a key of ours,
/// or a misspelling of one; or that '#' starts no comment.
std::string key_hint(const std::string& k) {
    if (k[0] == '#') return " (comments start with '//'; '#' starts none)";
    static const std::vector<std::pair<std::string, std::string>> other_names{
        {"lights", "light"},       {"lamp", "light"},          {"specular", "ks"},      {"diffuse", "kd"},
        {"resolution", "size"},    {"width", "size"},          {"height", "size"},      {"camera", "eye"},
        {"position", "eye"},       {"from", "eye"},            {"at", "look"},          {"target", "look"},
        {"lookat", "look"},        {"direction", "dir"},       {"shininess", "gloss"},  {"exponent", "gloss"},
        {"glossiness", "gloss"},   {"bg", "background"},       {"shadows", "shadow"},   {"fieldofview", "fov"},
        {"angle", "fov"},          {"ka", "ambient"},          {"smooth", "crease"},    {"autosmooth", "crease"},
        {"creaseangle", "crease"}};
    for (const auto& [other, ours] : other_names)
        if (k == other) return " (did you mean '" + ours + "'?)";
    return did_you_mean(k, kKeys);
}

}  // namespace

UserSettings parse_user_text(std::string_view text, const std::string& file_name) {
    Lexer lex(text, file_name, /*newlines=*/true);
    UserSettings u;
    std::map<std::string, FileLoc> seen;
    std::optional<glm::dvec3> look, dir;
    FileLoc look_loc{file_name, 1, 1}, up_loc{file_name, 1, 1};
    bool have_eye = false, have_up = false;
    for (;;) {
        Token key = lex.next();
        if (key.kind == TokenKind::End) break;
        if (key.kind == TokenKind::Newline) continue;
        if (key.kind != TokenKind::Word) lex.fail(key.pos, "expected a key, found '" + std::string(key.text) + "'");
        LineReader r{lex, key};
        const std::string k(key.text);
        if (k != "light") {
            auto [it, fresh] = seen.emplace(k, lex.loc(key.pos));
            if (!fresh)
                lex.fail(key.pos, "'" + k + "' given twice (first on line " + std::to_string(it->second.line) + ")");
        }
        if (k == "eye") {
            u.eye = r.position();
            have_eye = true;
        } else if (k == "look" || k == "dir") {
            if (seen.count(k == "look" ? "dir" : "look")) lex.fail(key.pos, "give either 'look' or 'dir', not both");
            (k == "look" ? look : dir) = k == "look" ? r.position() : r.vec3();
            look_loc = lex.loc(key.pos);
        } else if (k == "up") {
            u.up = r.vec3();
            up_loc = lex.loc(key.pos);
            have_up = true;
        } else if (k == "fov") {
            Token t = r.value("an angle in degrees");
            u.fov = lex.number(t);
            if (!(u.fov > 0 && u.fov < 180)) lex.fail(t.pos, "fov must lie strictly between 0 and 180 degrees, found " + std::string(t.text));
        } else if (k == "size") {
            u.size_loc = lex.loc(key.pos);
            u.width = static_cast<int>(lex.integer(r.value("a width and a height"), 1, 1 << 20));
            u.height = static_cast<int>(lex.integer(r.value("a width and a height"), 1, 1 << 20));
        } else if (k == "light") {
            Light l;
            l.position = r.position();
            l.intensity = r.at_least_zero("an intensity");
            if (!r.at_line_end()) l.color = r.color();
            u.lights.push_back(l);
        } else if (k == "ambient") {
            u.ambient = r.at_least_zero("an intensity");
        } else if (k == "kd") {
            u.kd = r.at_least_zero("a coefficient");
        } else if (k == "ks") {
            u.ks = r.at_least_zero("a coefficient");
        } else if (k == "gloss") {
            u.gloss = r.at_least_zero("an exponent");
        } else if (k == "shadow") {
            Token t = r.value("a factor");
            u.shadow = lex.number(t);
            if (!(u.shadow >= 0 && u.shadow < 1)) lex.fail(t.pos, "shadow factor must lie in [0, 1), found " + std::string(t.text));
        } else if (k == "background") {
            u.background = r.color();
        } else if (k == "crease") {
            Token t = r.value("an angle in degrees");
            u.crease = lex.number(t);
            if (!(*u.crease > 0 && *u.crease <= 180))
                lex.fail(t.pos, "crease angle must lie in (0, 180] degrees, found " + std::string(t.text));
        } else {
            lex.fail(key.pos, "unknown key '" + k + "'" + key_hint(k));
        }
        r.end_of_line();
    }
    // Missing: no line to show (the first line's echo would point at something else).
    const FileLoc top{file_name, 1, 1};
    if (!have_eye) throw InputError(top, "missing key 'eye'");
    if (!look && !dir) throw InputError(top, "missing key 'look' (or 'dir')");
    // Only directions matter: any finite vector not all zero gives one, whatever its size
    // (safe_normalize scales before it squares). Where look − eye would overflow, half of
    // each gives the same direction.
    glm::dvec3 f = look ? *look - u.eye : *dir;
    if (look && !std::isfinite(numerics::max_abs(f))) f = 0.5 * *look - 0.5 * u.eye;
    u.forward = numerics::safe_normalize(f);
    if (u.forward == glm::dvec3(0.0))
        lex.fail(look_loc, look ? "degenerate camera: 'look' equals 'eye'" : "degenerate camera: 'dir' is zero");
    const glm::dvec3 up = numerics::safe_normalize(u.up);
    if (up == glm::dvec3(0.0)) lex.fail(up_loc, "degenerate camera: 'up' is zero");
    // Parallel within a relative tolerance: the right vector would be mostly rounding noise.
    // Where `up` is not given, its default (0 1 0) meets the direction given.
    if (glm::length(glm::cross(u.forward, up)) < numerics::kUpParallel) {
        if (!have_up)
            lex.fail(look_loc, std::string("degenerate camera: ") + (look ? "'look' - 'eye'" : "'dir'") +
                                   " is parallel to the default 'up' (0 1 0): give an 'up'");
        lex.fail(up_loc, "degenerate camera: 'up' is parallel to the viewing direction");
    }
    u.up = up;
    return u;
}

bool looks_like_user_file(std::string_view text) {
    const std::string_view word = first_word(text);
    return std::find(kKeys.begin(), kKeys.end(), word) != kKeys.end();
}

UserSettings parse_user_file(const std::string& path, std::uint64_t max_file_bytes) {
    const InputFile in = read_text_input(path, max_file_bytes);
    try {
        return parse_user_text(in.bytes, in.name);
    } catch (const InputError& e) {
        std::string word;
        if (!looks_like_object_file(in.bytes, &word) || word.empty()) throw;
        throw e.reworded(e.message() + " (this looks like an object file: the object file comes first, then the "
                                       "user file)");
    }
}

}  // namespace sr
