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
    // UTF-8 and tabs as they are.
    EXPECT_EQ(echoed("caf\xC3\xA9\t\xE2\x82\xAC \xF0\x9F\x99\x82"), "caf\xC3\xA9\t\xE2\x82\xAC \xF0\x9F\x99\x82");
}

TEST(ErrorEcho, TheCaretStaysUnderItsByte) {
    // One '?' a byte: the caret under column 4 ('d') is 3 places in.
    const std::string r = sr::InputError(sr::FileLoc{"f.obj", 1, 4}, "bad", "\x01\x02\x03" "d").report();
    EXPECT_NE(r.find("\n  ???d\n     ^"), std::string::npos) << r;
}

}  // namespace
