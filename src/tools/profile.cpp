#include "profile.h"

#include "sr/file/lexer.h"

namespace sr::tools {

std::vector<ProfilePoint> parse_profile(std::string_view text, const std::string& file_name) {
    Lexer lex(text, file_name, /*newlines=*/true);
    std::vector<ProfilePoint> points;
    bool distinct = false;
    for (;;) {
        Token t = lex.next();
        if (t.kind == TokenKind::End) break;
        if (t.kind == TokenKind::Newline) continue;
        ProfilePoint p;
        p.r = lex.number(t);
        if (p.r < 0) lex.fail(t.pos, "radius must be >= 0, found '" + std::string(t.text) + "'");
        p.y = lex.number(lex.next());
        Token end = lex.next();
        if (end.kind != TokenKind::Newline && end.kind != TokenKind::End)
            lex.fail(end.pos, "expected the end of the line after 'radius height', found '" + std::string(end.text) + "'");
        if (!points.empty() && !(p == points.front())) distinct = true;
        points.push_back(p);
        if (end.kind == TokenKind::End) break;
    }
    if (!distinct)
        throw InputError(FileLoc{file_name, 1, 1}, points.empty() ? "profile has no points"
                                                                  : "profile needs at least two distinct points");
    return points;
}

}  // namespace sr::tools
