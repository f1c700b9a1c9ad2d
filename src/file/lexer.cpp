#include "sr/file/lexer.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <cmath>

namespace sr {

namespace {
/// parse_decimal's work: the result of reading `s`, std::errc::invalid_argument for text that
/// is not a decimal number, result_out_of_range for one beyond a double.
std::errc read_decimal(std::string_view s, double& out) {
    constexpr std::errc bad = std::errc::invalid_argument;
    if (s.empty()) return bad;
    size_t i = 0;
    bool negative = false;
    if (s[0] == '+' || s[0] == '-') {
        negative = s[0] == '-';
        i = 1;
    }
    // Only digits or '.' may start the magnitude: this rules out "inf", "nan" and hex.
    if (i >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) return bad;
    double v = 0;
    auto [end, ec] = std::from_chars(s.data() + i, s.data() + s.size(), v, std::chars_format::general);
    if (end != s.data() + s.size()) return bad;
    if (ec != std::errc()) return ec;
    if (!std::isfinite(v)) return std::errc::result_out_of_range;
    out = negative ? -v : v;
    return std::errc();
}
}  // namespace

bool parse_decimal(std::string_view s, double& out) { return read_decimal(s, out) == std::errc(); }

std::string beyond_double(std::string_view s) {
    double v = 0;
    if (read_decimal(s, v) != std::errc::result_out_of_range) return "";
    // Out of range one way or the other: the exponent's sign says which (a mantissa alone
    // cannot underflow, and an overflowing exponent with a tiny mantissa is still large).
    const std::size_t e = s.find_first_of("eE");
    const bool small = e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-';
    return small ? "is too close to 0 for a double (it would round to 0)" : "is beyond what a double holds";
}

std::string quoted(std::string_view word) {
    std::string q;
    q.reserve(word.size() + 2);
    return q.append(1, '\'').append(word).append(1, '\'');
}

std::string_view first_word(std::string_view text, std::string_view comment) {
    std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    for (;;) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (text.substr(i, comment.size()) != comment) break;
        while (i < text.size() && text[i] != '\n') ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ';' && j - i < 32) ++j;
    return text.substr(i, j - i);
}

Lexer::Lexer(std::string_view text, std::string file_name, bool newlines)
    : text_(text), file_(std::move(file_name)), here_{file_, 1, 1}, newlines_(newlines) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = line_start_ = 3;  // UTF-8 byte-order mark
}

std::string_view Lexer::line_at(int line) const {
    size_t start = 0;
    for (int l = 1; l < line; ++l) {
        start = text_.find('\n', start);
        if (start == std::string_view::npos) return {};
        ++start;
    }
    size_t end = text_.find_first_of("\r\n", start);
    return text_.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
}

void Lexer::fail(const FileLoc& loc, const std::string& what) const {
    throw InputError(loc, what, std::string(line_at(loc.line)));
}

namespace {

/// What a byte does to a word: 0 belongs to it, 1 ends it (white space, ';', '"', a
/// control byte), 2 ends it only when a second '/' follows (a comment).
enum : unsigned char { kInWord = 0, kEndsWord = 1, kSlash = 2 };
constexpr auto kWordClass = [] {
    struct Table {
        unsigned char of[256];
    } t{};
    for (int c = 0; c < 0x20; ++c) t.of[c] = kEndsWord;
    t.of[static_cast<unsigned char>(' ')] = t.of[static_cast<unsigned char>(';')] = kEndsWord;
    t.of[static_cast<unsigned char>('"')] = kEndsWord;
    t.of[static_cast<unsigned char>('/')] = kSlash;
    return t;
}();

}  // namespace

void Lexer::skip_blanks() {
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        if (c == '\n') {
            if (newlines_) return;
            ++pos_;
            ++line_;
            line_start_ = pos_;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++pos_;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
            const void* eol = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
            pos_ = eol ? static_cast<size_t>(static_cast<const char*>(eol) - text_.data()) : text_.size();
        } else {
            return;
        }
    }
}

Token Lexer::scan() {
    skip_blanks();
    Token t;
    t.pos = TextPos{line_, static_cast<int>(pos_ - line_start_) + 1};
    if (pos_ >= text_.size()) {
        t.kind = TokenKind::End;
        return t;
    }
    char c = text_[pos_];
    if (c == '\n') {
        ++pos_;
        ++line_;
        line_start_ = pos_;
        t.kind = TokenKind::Newline;
        return t;
    }
    if (c == ';') {
        t.kind = TokenKind::Semicolon;
        t.text = text_.substr(pos_++, 1);
        return t;
    }
    if (c == '"') {
        size_t end = pos_ + 1;
        while (end < text_.size() && text_[end] != '"' && text_[end] != '\n') ++end;
        if (end >= text_.size() || text_[end] != '"') fail(t.pos, "unterminated string");
        t.kind = TokenKind::String;
        t.text = text_.substr(pos_ + 1, end - pos_ - 1);
        pos_ = end + 1;
        return t;
    }
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
        char byte[8];
        std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(c));
        fail(t.pos, c == 0 ? "unexpected NUL byte (this is not a text file)"
                           : std::string("unexpected control character (byte ") + byte + ")");
    }
    // A word runs to white space, ';', '"', a control byte or "//".
    const char* const data = text_.data();
    size_t end = pos_;
    for (;;) {
        while (end < text_.size() && kWordClass.of[static_cast<unsigned char>(data[end])] == kInWord) ++end;
        if (end < text_.size() && data[end] == '/' && !(end + 1 < text_.size() && data[end + 1] == '/')) {
            ++end;  // a single '/' is part of the word
            continue;
        }
        break;
    }
    t.kind = TokenKind::Word;
    t.text = text_.substr(pos_, end - pos_);
    pos_ = end;
    return t;
}

Token Lexer::next() {
    if (has_peek_) {
        has_peek_ = false;
        return peeked_;
    }
    return scan();
}

const Token& Lexer::peek() {
    if (!has_peek_) {
        peeked_ = scan();
        has_peek_ = true;
    }
    return peeked_;
}

double Lexer::number(const Token& t) const {
    if (t.kind != TokenKind::Word)
        fail(t.pos, t.kind == TokenKind::End       ? "expected a number, found end of file"
                    : t.kind == TokenKind::Newline ? "expected a number, found end of line"
                                                   : "expected a number, found '" + std::string(t.text) + "'");
    double v;
    if (!parse_decimal(t.text, v)) {
        const std::string why = beyond_double(t.text);  // said so, where that is the reason
        fail(t.pos, why.empty() ? "bad number '" + std::string(t.text) + "'" : "number '" + std::string(t.text) + "' " + why);
    }
    return v;
}

long long Lexer::integer(const Token& t, long long lo, long long hi) const {
    double v = number(t);
    if (v != std::floor(v)) fail(t.pos, "expected an integer, found '" + std::string(t.text) + "'");
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
        fail(t.pos, "integer '" + std::string(t.text) + "' out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<long long>(v);
}

}  // namespace sr
