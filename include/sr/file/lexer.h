#pragma once
/// The tokenizer shared by object files and user files: words, numbers, strings, `;`,
/// optional end-of-line tokens; `//` comments, CRLF and a UTF-8 byte-order mark accepted.
#include <string>
#include <string_view>

#include "sr/util/error.h"

namespace sr {

enum class TokenKind { Word, String, Semicolon, Newline, End };

/// A place in the lexer's text: line and byte column, from 1 (the file is the lexer's).
/// One token and where it starts. A Word is any run of characters other than white space,
/// `;` and `"`; numbers are Words too, converted on demand by Lexer::number().
struct Token {
    TokenKind kind = TokenKind::End;
    std::string_view text;  ///< the word, or a string's contents without quotes: a view into the lexer's text
    TextPos pos;
};

class Lexer {
public:
    /// `text` must outlive the lexer and its tokens. With `newlines` true, each line end is a Newline token.
    Lexer(std::string_view text, std::string file_name, bool newlines = false);

    /// The next token (End forever at the end of the text).
    Token next();
    /// The next token without consuming it.
    const Token& peek();

    /// The token read as a finite decimal number, or an InputError at its position.
    double number(const Token& t) const;
    /// The token read as an integer in [lo, hi], or an InputError.
    long long integer(const Token& t, long long lo, long long hi) const;

    /// `pos` in this lexer's file.
    FileLoc loc(TextPos pos) const { return FileLoc{file_, pos.line, pos.column}; }
    /// The same, in a FileLoc the lexer keeps and rewrites: valid until the next call, for
    /// the builder calls made for every statement (no copy of the file name each time).
    const FileLoc& here(TextPos pos) {
        here_.line = pos.line;
        here_.column = pos.column;
        return here_;
    }

    /// An InputError at `loc` carrying that line of this text for a caret display.
    [[noreturn]] void fail(const FileLoc& loc, const std::string& what) const;
    [[noreturn]] void fail(TextPos pos, const std::string& what) const { fail(loc(pos), what); }
    const std::string& file_name() const { return file_; }

private:
    Token scan();
    void skip_blanks();
    std::string_view line_at(int line) const;

    std::string_view text_;
    std::string file_;
    FileLoc here_;
    bool newlines_;
    size_t pos_ = 0;
    int line_ = 1;
    size_t line_start_ = 0;
    bool has_peek_ = false;
    Token peeked_;
};

/// The first word of `text` — up to white space, ';' or 32 bytes — after a UTF-8
/// byte-order mark, white space and comments that start with `comment` ("//" in the paper's
/// formats, "#" in OBJ) and run to the line's end. For telling formats apart by content.
std::string_view first_word(std::string_view text, std::string_view comment = "//");

/// `'word'`, a word as the messages quote it.
std::string quoted(std::string_view word);

/// Parses a whole string as a finite decimal number (sign, fraction, exponent); false otherwise.
bool parse_decimal(std::string_view s, double& out);
/// Where `s` is written as parse_decimal takes a number but a double cannot hold it, why,
/// for a message: "is beyond what a double holds" (1e400) or "is too close to 0 for a
/// double (it would round to 0)" (1e-400); else "".
std::string beyond_double(std::string_view s);

}  // namespace sr
