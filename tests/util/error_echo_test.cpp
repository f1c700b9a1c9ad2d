// The source line an input error echoes: what a terminal shows as it is, and nothing it
// would take as a command or as half a character.
#include <string>

#include <gtest/gtest.h>

#include "sr/util/error.h"

namespace {

std::string echoed(std::string_view line, int column = 1) {
    const std::string r = sr::InputError(sr::FileLoc{"f.obj", 1, column}, "bad", line).report();
    const std::size_t first = r.find('\n') + 3, end = r.find('\n', first);  // "\n  LINE\n  CARET"
    return r.substr(first, end - first);
}

TEST(ErrorEcho, BytesATerminalWouldMisreadShowAsQuestionMarks) {
    // Control bytes (an escape sequence), DEL, a stray continuation byte, a lead byte cut
    // short, an overlong form and a surrogate: each byte a '?'.
    EXPECT_EQ(echoed("a\x1b[31mb\x7f" "c"), "a?[31mb?c");
    EXPECT_EQ(echoed("x\x80y\xC3" "z"), "x?y?z");
    EXPECT_EQ(echoed("\xC0\xAF \xED\xA0\x80"), "?? ???");
    EXPECT_EQ(echoed("\xFF\xFE"), "??");
    // Three- and four-byte forms beyond the range (E0 below A0, F4 above 8F, F5) and a C1
    // control (U+009B, an 8-bit CSI): '?' a byte; their neighbours at the ends kept.
    EXPECT_EQ(echoed("\xE0\x9F\xBF|\xF4\x90\x80\x80|\xF5\x80"), "???|????|??");
    EXPECT_EQ(echoed("\xC2\x9B" "2J \xE0\xA0\x80 \xF4\x8F\xBF\xBF"), "??2J \xE0\xA0\x80 \xF4\x8F\xBF\xBF");
    // UTF-8 and tabs as they are.
    EXPECT_EQ(echoed("caf\xC3\xA9\t\xE2\x82\xAC \xF0\x9F\x99\x82"), "caf\xC3\xA9\t\xE2\x82\xAC \xF0\x9F\x99\x82");
}

TEST(ErrorEcho, TheCaretStaysUnderItsCharacter) {
    // One '?' a byte: the caret under column 4 ('d') is 3 places in.
    const std::string r = sr::InputError(sr::FileLoc{"f.obj", 1, 4}, "bad", "\x01\x02\x03" "d").report();
    EXPECT_NE(r.find("\n  ???d\n     ^"), std::string::npos) << r;
    // A character of two or four bytes takes one column: the caret under byte 8 ('b') is
    // under the third character.
    const std::string u = sr::InputError(sr::FileLoc{"f.obj", 1, 8}, "bad", "\xC3\xA9\xF0\x9F\x99\x82" "xbogus").report();
    EXPECT_NE(u.find("\n  \xC3\xA9\xF0\x9F\x99\x82xbogus\n     ^"), std::string::npos) << u;
}

}  // namespace
