// The check of the user file: glossiness that renders badly.
#include <cmath>
#include <numbers>

#include "checks.h"
#include "message.h"
#include "sr/file/lexer.h"

namespace sr::lint {

void check_gloss(std::string_view text, const std::string& file_name, const Thresholds& t,
                 std::vector<Diagnostic>& out) {
    Lexer lex(text, file_name, /*newlines=*/true);
    bool line_start = true;
    for (Token tok = lex.next(); tok.kind != TokenKind::End; tok = lex.next()) {
        const bool is_key = line_start && tok.kind == TokenKind::Word;
        line_start = tok.kind == TokenKind::Newline;
        if (!is_key || tok.text != "gloss") continue;
        const Token value = lex.next();
        const double n = lex.number(value);  // the parser has accepted this file
        if (n == 0)
            warn(out, lex.loc(tok.pos),
                 "gloss 0: the specular term is ks wherever R.V > 0, a flat brightening of half of each lit "
                 "surface instead of a highlight");
        else if (n > t.gloss_max)
            warn(out, lex.loc(tok.pos),
                 "gloss " + std::string(value.text) + " is above 10^4: the highlight is a spot " +
                     num(std::acos(std::pow(0.5, 1.0 / n)) * 2 * 180 / std::numbers::pi) +
                     " degrees wide at half height, easily missed between vertices and samples");
    }
}

}  // namespace sr::lint
