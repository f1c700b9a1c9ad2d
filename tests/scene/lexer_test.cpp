// The tokenizer: token kinds, positions (line and byte column from 1), comments, CRLF,
// the byte-order mark, and the number syntax of docs/scene-format.md.
#include <gtest/gtest.h>

#include "sr/file/lexer.h"

namespace {

using sr::Lexer;
using sr::Token;
using sr::TokenKind;

std::vector<Token> all_tokens(std::string_view text, bool newlines = false) {
    Lexer lex(text, "t.obj", newlines);
    std::vector<Token> out;
    for (;;) {
        Token t = lex.next();
        out.push_back(t);
        if (t.kind == TokenKind::End) return out;
    }
}

TEST(Lexer, WordsSemicolonsAndPositions) {
    auto t = all_tokens("define a\n  V1 0 -1.5;\tdefend;");
    ASSERT_EQ(t.size(), 9u);
    const struct {
        TokenKind kind;
        const char* text;
        int line, column;
    } want[] = {{TokenKind::Word, "define", 1, 1}, {TokenKind::Word, "a", 1, 8},     {TokenKind::Word, "V1", 2, 3},
                {TokenKind::Word, "0", 2, 6},      {TokenKind::Word, "-1.5", 2, 8},  {TokenKind::Semicolon, ";", 2, 12},
                {TokenKind::Word, "defend", 2, 14}, {TokenKind::Semicolon, ";", 2, 20}, {TokenKind::End, "", 2, 21}};
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_EQ(t[i].kind, want[i].kind) << i;
        EXPECT_EQ(t[i].text, want[i].text) << i;
        EXPECT_EQ(t[i].pos.line, want[i].line) << i;
        EXPECT_EQ(t[i].pos.column, want[i].column) << i;
    }
}

TEST(Lexer, LocationsAreInItsFile) {
    Lexer lex("a\n  b", "t.obj");
    lex.next();
    const Token b = lex.next();
    const sr::FileLoc loc = lex.loc(b.pos);
    EXPECT_EQ(loc.file, "t.obj");
    EXPECT_EQ(loc.line, 2);
    EXPECT_EQ(loc.column, 3);
    const sr::FileLoc& here = lex.here(b.pos);
    EXPECT_EQ(here.file, "t.obj");
    EXPECT_EQ(here.line, 2);
    EXPECT_EQ(here.column, 3);
}

TEST(Lexer, CommentRunsToEndOfLine) {
    auto t = all_tokens("a // b ; c\nd//e\n// only\nf");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].text, "a");
    EXPECT_EQ(t[1].text, "d");  // a comment may follow a word without a space
    EXPECT_EQ(t[2].text, "f");
    EXPECT_EQ(t[2].pos.line, 4);
    EXPECT_EQ(t[2].pos.column, 1);
}

TEST(Lexer, SingleSlashIsPartOfAWord) {
    auto t = all_tokens("a/b");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].text, "a/b");
}

TEST(Lexer, CrlfCountsLinesOnceAndColumnsIgnoreCr) {
    auto t = all_tokens("a;\r\n  b;\r\n\r\nc\r\n");
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(t[2].text, "b");
    EXPECT_EQ(t[2].pos.line, 2);
    EXPECT_EQ(t[2].pos.column, 3);
    EXPECT_EQ(t[4].text, "c");
    EXPECT_EQ(t[4].pos.line, 4);
    EXPECT_EQ(t[4].pos.column, 1);
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
    auto t = all_tokens("\xEF\xBB\xBF" "define x");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].text, "define");  // not "\xEF\xBB\xBF" "define"
    EXPECT_EQ(t[0].pos.column, 1);   // columns count from the first byte after the mark
    EXPECT_EQ(t[1].pos.column, 8);
}

TEST(Lexer, ByteOrderMarkOnlyAtTheStart) {
    auto t = all_tokens("a \xEF\xBB\xBF");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[1].text, "\xEF\xBB\xBF");
}

TEST(Lexer, StringsKeepTheirContents) {
    auto t = all_tokens("include \"sub dir/a.obj\";");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[1].kind, TokenKind::String);
    EXPECT_EQ(t[1].text, "sub dir/a.obj");
    EXPECT_EQ(t[1].pos.column, 9);
    EXPECT_EQ(t[2].kind, TokenKind::Semicolon);
    EXPECT_EQ(t[2].pos.column, 24);
}

TEST(Lexer, UnterminatedStringIsAnError) {
    try {
        all_tokens("x\n  include \"abc\n\";");
        FAIL() << "no error";
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:2:11: error: unterminated string");
    }
}

TEST(Lexer, ControlCharacterIsAnError) {
    try {
        all_tokens("ab \x01");
        FAIL() << "no error";
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:1:4: error: unexpected control character (byte 0x01)");
    }
}

TEST(Lexer, NewlineTokensWhenAsked) {
    auto t = all_tokens("eye 1\n\nfov 2 // c\r\n", /*newlines=*/true);
    std::vector<TokenKind> kinds;
    for (const Token& k : t) kinds.push_back(k.kind);
    EXPECT_EQ(kinds, (std::vector<TokenKind>{TokenKind::Word, TokenKind::Word, TokenKind::Newline, TokenKind::Newline,
                                             TokenKind::Word, TokenKind::Word, TokenKind::Newline, TokenKind::End}));
    EXPECT_EQ(t[4].pos.line, 3);
    EXPECT_EQ(t[6].pos.line, 3);
    EXPECT_EQ(t[6].pos.column, 12);  // the '\n' after "fov 2 // c\r"
}

TEST(Lexer, PeekDoesNotConsume) {
    Lexer lex("a b", "t.obj");
    EXPECT_EQ(lex.peek().text, "a");
    EXPECT_EQ(lex.peek().text, "a");
    EXPECT_EQ(lex.next().text, "a");
    EXPECT_EQ(lex.next().text, "b");
    EXPECT_EQ(lex.next().kind, TokenKind::End);
    EXPECT_EQ(lex.next().kind, TokenKind::End);
}

TEST(Lexer, DecimalNumbersAccepted) {
    const struct {
        const char* text;
        double value;
    } ok[] = {{"0", 0},       {"-1.5", -1.5},  {"+2", 2},      {"2e-3", 2e-3},  {"1E+5", 1e5},
              {".5", 0.5},    {"-.25", -0.25}, {"3.", 3},      {"007", 7},      {"1.7976931348623157e308", 1.7976931348623157e308},
              {"1e-310", 1e-310}};
    for (const auto& c : ok) {
        double v = -999;
        EXPECT_TRUE(sr::parse_decimal(c.text, v)) << c.text;
        EXPECT_EQ(v, c.value) << c.text;
    }
}

TEST(Lexer, NonDecimalNumbersRefused) {
    for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "+inf", "infinity", "1e999", "-1e999", "1e-999",
                            "1.5x", "1..2", "1e", "e5", "--1", "+-1", "0x10", "1,5", "", "-", ".", "1 2", "1_000"}) {
        double v = 0;
        EXPECT_FALSE(sr::parse_decimal(bad, v)) << "'" << bad << "'";
    }
}

TEST(Lexer, NumberErrorsNameTheToken) {
    Lexer lex("  1.5x ;", "t.obj");
    Token t = lex.next();
    try {
        lex.number(t);
        FAIL() << "no error";
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:1:3: error: bad number '1.5x'");
        // The report shows the source line with a caret under the token.
        EXPECT_EQ(e.report(), "t.obj:1:3: error: bad number '1.5x'\n    1.5x ;\n    ^");
    }
    Token semi = lex.next();
    try {
        lex.number(semi);
        FAIL() << "no error";
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:1:8: error: expected a number, found ';'");
    }
}

TEST(Lexer, IntegerRange) {
    Lexer lex("5 2.5 0 1e3", "t.obj");
    EXPECT_EQ(lex.integer(lex.next(), 1, 10), 5);
    try {
        lex.integer(lex.next(), 1, 10);
        FAIL();
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:1:3: error: expected an integer, found '2.5'");
    }
    try {
        lex.integer(lex.next(), 1, 10);
        FAIL();
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:1:7: error: integer '0' out of range [1, 10]");
    }
    EXPECT_EQ(lex.integer(lex.next(), 1, 1000), 1000);
}

TEST(Lexer, CaretKeepsTabs) {
    sr::InputError e(sr::FileLoc{"f", 1, 3}, "x", "\t\tab");
    EXPECT_EQ(e.report(), "f:1:3: error: x\n  \t\tab\n  \t\t^");
}

}  // namespace
