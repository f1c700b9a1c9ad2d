#include "sr/file/parser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sr/file/lexer.h"

namespace sr {
namespace fs = std::filesystem;

bool parse_color(std::string_view w, glm::vec3& out) {
    struct Named {
        const char* name;
        unsigned rgb;
    };
    static constexpr Named names[] = {
        {"white", 0xFFFFFF}, {"black", 0x000000}, {"red", 0xFF0000},    {"green", 0x00FF00},
        {"blue", 0x0000FF},  {"yellow", 0xFFFF00}, {"cyan", 0x00FFFF},  {"magenta", 0xFF00FF},
        {"gray", 0x808080},  {"grey", 0x808080},  {"orange", 0xFFA500}, {"brown", 0xA52A2A},
        {"pink", 0xFFC0CB},  {"purple", 0x800080}};
    unsigned rgb = 0;
    bool found = false;
    if (w.size() == 7 && w[0] == '#' &&
        std::all_of(w.begin() + 1, w.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); })) {
        rgb = static_cast<unsigned>(std::stoul(std::string(w.substr(1)), nullptr, 16));
        found = true;
    }
    for (const Named& n : names)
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
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
    });
}

std::string read_file(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(FileLoc{path, 1, 1}, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(FileLoc{path, 1, 1}, "cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(FileLoc{path, 1, 1}, "cannot read file");
    return ss.str();
}

namespace {

bool is_vertex_name(const std::string& s) {
    return s.size() >= 2 && s[0] == 'V' && std::all_of(s.begin() + 1, s.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
           });
}

std::string describe(const Token& t) {
    switch (t.kind) {
        case TokenKind::End: return "end of file";
        case TokenKind::Semicolon: return "';'";
        case TokenKind::String: return "string \"" + t.text + "\"";
        default: return "'" + t.text + "'";
    }
}

/// One object-file parse, with its include bookkeeping.
class Parser {
public:
    explicit Parser(ObjectBuilder& b) : builder_(b) {}

    void parse_file(const std::string& path, const fs::path& key) {
        stack_.push_back(key);
        included_.push_back(key);
        std::string text = read_file(path);
        parse_text(text, path, fs::path(path).parent_path());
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
            lex.fail(t.loc, std::string("expected ';' after ") + after + ", found " + describe(t));
    }

    std::string word(Lexer& lex, const char* what) {
        Token t = lex.next();
        if (t.kind != TokenKind::Word) lex.fail(t.loc, std::string("expected ") + what + ", found " + describe(t));
        return t.text;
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
                    lex.fail(f.loc, "expected a quoted file name after 'include', found " + describe(f));
                expect_semicolon(lex, "include");
                include(lex, f, folder);
            } else if (t.kind == TokenKind::Word &&
                       (t.text == "call" || t.text == "P" || t.text == "defend" || is_vertex_name(t.text))) {
                lex.fail(t.loc, "'" + t.text + "' outside a define block");
            } else {
                lex.fail(t.loc, "expected 'define' or 'include', found " + describe(t));
            }
        }
    }

    void include(Lexer& lex, const Token& f, const fs::path& folder) {
        fs::path p = fs::path(f.text).is_absolute() ? fs::path(f.text) : folder / f.text;
        std::error_code ec;
        fs::path key = fs::weakly_canonical(p, ec);
        if (ec) key = p.lexically_normal();
        if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) {
            std::string chain;
            for (const auto& s : stack_) chain += s.filename().string() + " -> ";
            lex.fail(f.loc, "include cycle: " + chain + key.filename().string());
        }
        if (std::find(included_.begin(), included_.end(), key) != included_.end()) return;
        if (!fs::exists(p, ec)) lex.fail(f.loc, "included file '" + p.string() + "' not found");
        if (stack_.size() >= 64) lex.fail(f.loc, "includes nested more than 64 deep");
        parse_file(p.string(), key);
    }

    void define_block(Lexer& lex, const Token& define_tok) {
        Token name = lex.next();
        if (name.kind != TokenKind::Word || !is_object_name(name.text))
            lex.fail(name.loc, "expected an object name after 'define', found " + describe(name));
        if (lex.peek().kind == TokenKind::Semicolon) lex.next();  // tolerate "define NAME;"
        builder_.define(name.text, define_tok.loc);
        defined_anything = true;
        for (;;) {
            Token t = lex.next();
            if (t.kind == TokenKind::End)
                lex.fail(t.loc, "unterminated define '" + name.text + "' (opened at line " +
                                    std::to_string(define_tok.loc.line) + ", column " +
                                    std::to_string(define_tok.loc.column) + ")");
            if (t.kind != TokenKind::Word) lex.fail(t.loc, "expected a statement, found " + describe(t));
            if (t.text == "defend") {
                expect_semicolon(lex, "defend");
                builder_.defend(t.loc);
                return;
            }
            if (t.text == "define") lex.fail(t.loc, "'define' inside define '" + name.text + "' (missing 'defend;'?)");
            if (t.text == "include") lex.fail(t.loc, "'include' is allowed at top level only");
            if (t.text == "P") {
                polygon(lex, t);
            } else if (t.text == "call") {
                call(lex, t);
            } else if (is_vertex_name(t.text)) {
                glm::dvec3 p;
                for (int i = 0; i < 3; ++i) {
                    Token n = lex.next();
                    if (n.kind == TokenKind::Semicolon)
                        lex.fail(n.loc, "vertex '" + t.text + "' needs 3 coordinates, found " + std::to_string(i));
                    p[i] = lex.number(n);
                }
                expect_semicolon(lex, "the vertex's 3 coordinates");
                builder_.vertex(t.text, p, t.loc);
            } else {
                lex.fail(t.loc, "unknown statement '" + t.text + "'");
            }
        }
    }

    void polygon(Lexer& lex, const Token& p_tok) {
        Token c = lex.next();
        glm::vec3 color;
        if (c.kind != TokenKind::Word || !parse_color(c.text, color))
            lex.fail(c.loc, "expected a colour (a name or #RRGGBB), found " + describe(c));
        std::vector<VertexRef> refs;
        for (;;) {
            Token v = lex.next();
            if (v.kind == TokenKind::Semicolon) break;
            if (v.kind != TokenKind::Word)
                lex.fail(v.loc, "expected a vertex name or ';', found " + describe(v));
            if (!is_vertex_name(v.text))
                lex.fail(v.loc, "expected a vertex name (V...) or ';', found '" + v.text + "'");
            refs.push_back({v.text, v.loc});
        }
        if (refs.size() < 3)
            lex.fail(p_tok.loc, "polygon needs at least 3 vertices, found " + std::to_string(refs.size()));
        builder_.polygon(color, refs, p_tok.loc);
    }

    void call(Lexer& lex, const Token& call_tok) {
        Token name = lex.next();
        if (name.kind != TokenKind::Word || !is_object_name(name.text))
            lex.fail(name.loc, "expected an object name after 'call', found " + describe(name));
        std::vector<Transform> ts;
        for (;;) {
            Token t = lex.next();
            if (t.kind == TokenKind::Semicolon) break;
            if (t.kind != TokenKind::Word) lex.fail(t.loc, "expected a transform or ';', found " + describe(t));
            Transform tr{Transform::Kind::Translate, glm::dvec3(0.0), 0, t.loc};
            if (t.text == "translate") {
                for (int i = 0; i < 3; ++i) tr.value[i] = lex.number(lex.next());
            } else if (t.text == "rotate" || t.text == "mirror") {
                tr.kind = t.text == "rotate" ? Transform::Kind::Rotate : Transform::Kind::Mirror;
                Token a = lex.next();
                if (a.kind != TokenKind::Word || (a.text != "x" && a.text != "y" && a.text != "z"))
                    lex.fail(a.loc, "expected axis x, y or z after '" + t.text + "', found " + describe(a));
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
                    if (tr.value[i] == 0) lex.fail(factor[i].loc, "scale factor must be non-zero");
            } else {
                lex.fail(t.loc, "unknown transform '" + t.text + "' (translate, rotate, scale or mirror)");
            }
            ts.push_back(tr);
        }
        builder_.call(name.text, name.loc, ts, call_tok.loc);
    }

    ObjectBuilder& builder_;
    std::vector<fs::path> stack_;     // files being read, outermost first
    std::vector<fs::path> included_;  // every file read so far
};

fs::path file_key(const std::string& path) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(path, ec);
    return ec ? fs::path(path).lexically_normal() : key;
}

}  // namespace

void parse_object_file(const std::string& path, ObjectBuilder& builder) {
    Parser p(builder);
    p.parse_file(path, file_key(path));
    if (!p.defined_anything) throw InputError(FileLoc{path, 1, 1}, "no object defined: nothing to render");
}

void parse_object_text(std::string_view text, const std::string& file_name, ObjectBuilder& builder) {
    Parser p(builder);
    p.parse_text(text, file_name, fs::current_path());
    if (!p.defined_anything) throw InputError(FileLoc{file_name, 1, 1}, "no object defined: nothing to render");
}

}  // namespace sr
