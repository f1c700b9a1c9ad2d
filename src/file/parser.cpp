#include "sr/file/parser.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <span>

#include "sr/file/lexer.h"
#include "sr/util/limits.h"
#include "sr/util/suggest.h"

namespace sr {
namespace fs = std::filesystem;

namespace {

/// ASCII letters and digits, as std::isalnum and std::isxdigit in the "C" locale, inline.
bool is_alnum(char c) {
    const auto u = static_cast<unsigned char>(c);
    return static_cast<unsigned char>((u | 0x20) - 'a') < 26 || static_cast<unsigned char>(u - '0') < 10;
}
/// The value of a hexadecimal digit, or -1.
int hex_digit(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (static_cast<unsigned char>(u - '0') < 10) return u - '0';
    if (static_cast<unsigned char>((u | 0x20) - 'a') < 6) return (u | 0x20) - 'a' + 10;
    return -1;
}

}  // namespace

namespace {
struct NamedColor {
    const char* name;
    unsigned rgb;
};
constexpr NamedColor kNamedColors[] = {
    {"white", 0xFFFFFF}, {"black", 0x000000}, {"red", 0xFF0000},    {"green", 0x00FF00},
    {"blue", 0x0000FF},  {"yellow", 0xFFFF00}, {"cyan", 0x00FFFF},  {"magenta", 0xFF00FF},
    {"gray", 0x808080},  {"grey", 0x808080},  {"orange", 0xFFA500}, {"brown", 0xA52A2A},
    {"pink", 0xFFC0CB},  {"purple", 0x800080}};
}  // namespace

std::string color_hint(std::string_view word) {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const NamedColor& n : kNamedColors) out.emplace_back(n.name);
        return out;
    }();
    return did_you_mean(word, names);
}

bool parse_color(std::string_view w, glm::vec3& out) {
    unsigned rgb = 0;
    bool found = false;
    if (w.size() == 7 && w[0] == '#') {
        found = true;
        for (char c : w.substr(1)) {
            const int d = hex_digit(c);
            found = found && d >= 0;
            rgb = rgb * 16 + static_cast<unsigned>(d);
        }
    }
    for (const NamedColor& n : kNamedColors)
        if (!found && w == n.name) {
            rgb = n.rgb;
            found = true;
        }
    if (!found) return false;
    out = glm::vec3(static_cast<float>((rgb >> 16) & 255u), static_cast<float>((rgb >> 8) & 255u),
                    static_cast<float>(rgb & 255u)) / 255.0f;
    return true;
}

bool is_object_name(std::string_view s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return is_alnum(c) || c == '_' || c == '.' || c == '-'; });
}

namespace {

bool is_vertex_name(std::string_view s) {
    return s.size() >= 2 && s[0] == 'V' && std::all_of(s.begin() + 1, s.end(), [](char c) { return is_alnum(c) || c == '_'; });
}

std::string describe(const Token& t) {
    switch (t.kind) {
        case TokenKind::End: return "end of file";
        case TokenKind::Semicolon: return "';'";
        case TokenKind::String: return "string \"" + std::string(t.text) + "\"";
        default: return quoted(t.text);
    }
}

/// One object-file parse, with its include bookkeeping: files are known by device and
/// inode, so a file reached again through another name (a hard or symbolic link) is the
/// same file.
class Parser {
public:
    Parser(ObjectBuilder& b, std::uint64_t max_file_bytes) : builder_(b), max_file_bytes_(max_file_bytes) {}

    void parse_input(const InputFile& in) {
        stack_.push_back({in.id, in.name});
        included_.push_back(in.id);
        parse_text(in.bytes, in.name, in.folder);
        stack_.pop_back();
    }

    void parse_text(std::string_view text, const std::string& name, const fs::path& folder) {
        Lexer lex(text, name);
        try {
            top_level(lex, folder);
        } catch (const InputError& e) {
            // Builder errors carry no source line: add it when the error is in this file.
            if (e.loc().file == name && e.report() == e.headline()) lex.fail(e.loc(), e.message());
            throw;
        }
    }

    bool defined_anything = false;

private:
    void expect_semicolon(Lexer& lex, const char* after) {
        Token t = lex.next();
        if (t.kind != TokenKind::Semicolon)
            lex.fail(t.pos, std::string("expected ';' after ") + after + ", found " + describe(t));
    }

    void top_level(Lexer& lex, const fs::path& folder) {
        for (;;) {
            Token t = lex.next();
            if (t.kind == TokenKind::End) return;
            if (t.kind == TokenKind::Word && t.text == "define") {
                define_block(lex, t);
            } else if (t.kind == TokenKind::Word && t.text == "include") {
                Token f = lex.next();
                if (f.kind != TokenKind::String)
                    lex.fail(f.pos, "expected a quoted file name after 'include', found " + describe(f));
                expect_semicolon(lex, "include");
                include(lex, f, folder);
            } else if (t.kind == TokenKind::Word &&
                       (t.text == "call" || t.text == "P" || t.text == "defend" || is_vertex_name(t.text))) {
                lex.fail(t.pos, quoted(t.text) + " outside a define block");
            } else if (t.kind == TokenKind::Word && t.text[0] == '#') {
                lex.fail(t.pos, "comments start with '//'; '#' starts none");
            } else {
                lex.fail(t.pos, "expected 'define' or 'include', found " + describe(t) +
                                    (t.kind == TokenKind::Word ? did_you_mean(t.text, {"define", "include"}) : ""));
            }
        }
    }

    void include(Lexer& lex, const Token& f, const fs::path& folder) {
        const fs::path p = fs::path(f.text).is_absolute() ? fs::path(f.text) : folder / f.text;
        // Known without opening it (a FIFO would block): a file being read is a cycle, one
        // read before is not read again.
        struct stat st {};
        if (::stat(p.c_str(), &st) == 0) {
            const FileId id{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
            auto open = std::find_if(stack_.begin(), stack_.end(), [&](const Open& o) { return o.id == id; });
            if (open != stack_.end()) {
                std::string chain;
                for (const Open& o : stack_) chain += fs::path(o.name).filename().string() + " -> ";
                lex.fail(f.pos, "include cycle: " + chain + p.filename().string());
            }
            if (std::find(included_.begin(), included_.end(), id) != included_.end()) return;
        }
        if (stack_.size() >= 64) lex.fail(f.pos, "includes nested more than 64 deep");
        const NamedAt at{lex.loc(f.pos), "included file"};
        parse_input(read_text_input(p.string(), max_file_bytes_, &at));
    }

    void define_block(Lexer& lex, const Token& define_tok) {
        Token name = lex.next();
        if (name.kind != TokenKind::Word || !is_object_name(name.text))
            lex.fail(name.pos, "expected an object name after 'define', found " + describe(name));
        if (lex.peek().kind == TokenKind::Semicolon) lex.next();  // tolerate "define NAME;"
        const std::string object(name.text);
        builder_.define(object, lex.loc(define_tok.pos));
        defined_anything = true;
        for (;;) {
            Token t = lex.next();
            if (t.kind == TokenKind::End)
                lex.fail(t.pos, "unterminated define '" + object + "' (opened at line " +
                                    std::to_string(define_tok.pos.line) + ", column " +
                                    std::to_string(define_tok.pos.column) + ")");
            if (t.kind != TokenKind::Word) lex.fail(t.pos, "expected a statement, found " + describe(t));
            if (t.text == "defend") {
                expect_semicolon(lex, "defend");
                builder_.defend(lex.here(t.pos));
                return;
            }
            if (t.text == "define") lex.fail(t.pos, "'define' inside define '" + object + "' (missing 'defend;'?)");
            if (t.text == "include") lex.fail(t.pos, "'include' is allowed at top level only");
            if (t.text == "P") {
                polygon(lex, t);
            } else if (t.text == "call") {
                call(lex, t);
            } else if (is_vertex_name(t.text)) {
                glm::dvec3 p;
                for (int i = 0; i < 3; ++i) {
                    Token n = lex.next();
                    if (n.kind == TokenKind::Semicolon)
                        lex.fail(n.pos, "vertex '" + std::string(t.text) + "' needs 3 coordinates, found " +
                                            std::to_string(i));
                    p[i] = lex.number(n);
                }
                expect_semicolon(lex, "the vertex's 3 coordinates");
                builder_.vertex(t.text, p, lex.here(t.pos));
            } else if (t.text[0] == '#') {
                lex.fail(t.pos, "comments start with '//'; '#' starts none");
            } else if (t.text[0] == 'v' && is_vertex_name(std::string(1, 'V').append(t.text.substr(1)))) {
                lex.fail(t.pos, "unknown statement '" + std::string(t.text) +
                                    "' (vertex names start with an upper-case 'V')");
            } else if (t.text == "p") {
                lex.fail(t.pos, "unknown statement 'p' (the polygon statement is an upper-case 'P')");
            } else {
                lex.fail(t.pos, "unknown statement '" + std::string(t.text) + "'" +
                                    did_you_mean(t.text, {"call", "defend", "define", "include"}));
            }
        }
    }

    void polygon(Lexer& lex, const Token& p_tok) {
        Token c = lex.next();
        glm::vec3 color;
        if (c.kind != TokenKind::Word || !parse_color(c.text, color))
            lex.fail(c.pos, "expected a colour (a name or #RRGGBB), found " + describe(c) +
                                (c.kind == TokenKind::Word ? color_hint(c.text) : ""));
        if (refs_file_ != lex.file_name()) {  // the first polygon, or one of an included file
            refs_file_ = lex.file_name();
            for (VertexRef& r : refs_) r.loc.file = refs_file_;
        }
        std::size_t count = 0;
        for (;;) {
            Token v = lex.next();
            if (v.kind == TokenKind::Semicolon) break;
            if (v.kind != TokenKind::Word)
                lex.fail(v.pos, "expected a vertex name or ';', found " + describe(v));
            if (!is_vertex_name(v.text))
                lex.fail(v.pos, "expected a vertex name (V...) or ';', found '" + std::string(v.text) + "'");
            if (count == refs_.size()) refs_.push_back({{}, lex.loc({})});
            VertexRef& r = refs_[count++];  // kept from one polygon to the next, none allocated again
            r.name = v.text;
            r.loc.line = v.pos.line;
            r.loc.column = v.pos.column;
        }
        if (count < 3) lex.fail(p_tok.pos, "polygon needs at least 3 vertices, found " + std::to_string(count));
        builder_.polygon(color, std::span<const VertexRef>(refs_.data(), count), lex.here(p_tok.pos));
    }

    void call(Lexer& lex, const Token& call_tok) {
        Token name = lex.next();
        if (name.kind != TokenKind::Word || !is_object_name(name.text))
            lex.fail(name.pos, "expected an object name after 'call', found " + describe(name));
        std::vector<Transform> ts;
        for (;;) {
            Token t = lex.next();
            if (t.kind == TokenKind::Semicolon) break;
            if (t.kind != TokenKind::Word) lex.fail(t.pos, "expected a transform or ';', found " + describe(t));
            Transform tr{Transform::Kind::Translate, glm::dvec3(0.0), 0, lex.loc(t.pos)};
            if (t.text == "translate") {
                for (int i = 0; i < 3; ++i) tr.value[i] = lex.number(lex.next());
            } else if (t.text == "rotate" || t.text == "mirror") {
                tr.kind = t.text == "rotate" ? Transform::Kind::Rotate : Transform::Kind::Mirror;
                Token a = lex.next();
                if (a.kind != TokenKind::Word || (a.text != "x" && a.text != "y" && a.text != "z"))
                    lex.fail(a.pos, "expected axis x, y or z after '" + std::string(t.text) + "', found " + describe(a));
                tr.axis = a.text[0] - 'x';
                if (tr.kind == Transform::Kind::Rotate) tr.value.x = lex.number(lex.next());
            } else if (t.text == "scale") {
                tr.kind = Transform::Kind::Scale;
                Token factor[3] = {lex.next(), {}, {}};
                tr.value = glm::dvec3(lex.number(factor[0]));
                factor[1] = factor[2] = factor[0];
                double dummy;
                if (lex.peek().kind == TokenKind::Word && parse_decimal(lex.peek().text, dummy)) {
                    factor[1] = lex.next();
                    tr.value.y = lex.number(factor[1]);
                    factor[2] = lex.next();
                    tr.value.z = lex.number(factor[2]);
                }
                for (int i = 0; i < 3; ++i)  // point at the factor that is zero
                    if (tr.value[i] == 0) lex.fail(factor[i].pos, "scale factor must be non-zero");
            } else {
                const std::string hint = did_you_mean(t.text, {"translate", "rotate", "scale", "mirror"});
                lex.fail(t.pos, "unknown transform '" + std::string(t.text) + "'" +
                                    (hint.empty() ? " (translate, rotate, scale or mirror)" : hint));
            }
            ts.push_back(tr);
        }
        builder_.call(std::string(name.text), lex.loc(name.pos), ts, lex.loc(call_tok.pos));
    }

    struct Open {
        FileId id;
        std::string name;
    };
    ObjectBuilder& builder_;
    std::uint64_t max_file_bytes_;
    std::vector<Open> stack_;         // files being read, outermost first
    std::vector<FileId> included_;    // every file read so far
    std::vector<VertexRef> refs_;     // the vertex references of the polygon being read
    std::string refs_file_;           // the file their FileLocs name
};

}  // namespace

void parse_object_input(const InputFile& in, ObjectBuilder& builder, std::uint64_t max_file_bytes) {
    Parser p(builder, max_file_bytes);
    p.parse_input(in);
    if (!p.defined_anything) throw InputError(FileLoc{in.name, 1, 1}, "no object defined: nothing to render");
}

void parse_object_file(const std::string& path, ObjectBuilder& builder, std::uint64_t max_file_bytes) {
    parse_object_input(read_text_input(path, max_file_bytes), builder, max_file_bytes);
}

void parse_object_text(std::string_view text, const std::string& file_name, ObjectBuilder& builder) {
    Parser p(builder, Limits{}.max_file_bytes);
    p.parse_text(text, file_name, fs::current_path());
    if (!p.defined_anything) throw InputError(FileLoc{file_name, 1, 1}, "no object defined: nothing to render");
}

}  // namespace sr
