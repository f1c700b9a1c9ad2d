// "Did you mean": which known word a mistyped one is taken for.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sr/util/suggest.h"

namespace {

const std::vector<std::string> kOptions = {"--size", "--shading", "--wireframe", "--threads", "--quiet", "--stats",
                                           "--stats-json", "--output"};
const std::vector<std::string> kKeys = {"eye", "look", "dir", "up", "fov", "size", "light", "ambient", "kd", "ks"};

TEST(Suggest, SlipsWithinTheirAllowance) {
    EXPECT_EQ(sr::nearest_word("--sze", kOptions), "--size");
    EXPECT_EQ(sr::nearest_word("--shadng", kOptions), "--shading");
    EXPECT_EQ(sr::nearest_word("ligth", kKeys), "light");   // a swap
    EXPECT_EQ(sr::nearest_word("LIGHT", kKeys), "light");   // case ignored
    EXPECT_EQ(sr::nearest_word("--bogus", kOptions), "");   // nothing near
    EXPECT_EQ(sr::nearest_word("xyz", kKeys), "");
}

TEST(Suggest, AWordCutShortIsTakenForTheOneItBegins) {
    // "--wire" is two edits from "--size" but begins only "--wireframe".
    EXPECT_EQ(sr::nearest_word("--wire", kOptions), "--wireframe");
    EXPECT_EQ(sr::nearest_word("amb", kKeys), "ambient");
    EXPECT_EQ(sr::nearest_word("--thr", kOptions), "--threads");
    // Too short to tell, or the beginning of several: the edit distance decides.
    EXPECT_EQ(sr::nearest_word("--st", kOptions), "");  // --stats or --stats-json; 2 letters
    EXPECT_EQ(sr::nearest_word("--stat", kOptions), "--stats");  // begins both: one edit from --stats
}

TEST(Suggest, AShortWordWithTheWrongEnding) {
    // Three edits from "--shading", beyond a 7-letter word's two; all but its last letter
    // begins it alone.
    EXPECT_EQ(sr::nearest_word("--shade", kOptions), "--shading");
    EXPECT_EQ(sr::nearest_word("--sizes", kOptions), "--size");  // one edit: the distance finds it
    // The stem rule alone: "--shadx" begins nothing and is three edits from "--shading",
    // beyond a 7-letter word's two; "--shad" begins it alone. A stem of two letters is too
    // short to tell.
    EXPECT_EQ(sr::nearest_word("--shadx", kOptions), "--shading");
    EXPECT_EQ(sr::nearest_word("--shx", kOptions), "");
}

TEST(Suggest, AWordWithLettersLeftOut) {
    // Two letters short of "light", beyond a 3-letter word's one edit, and in no other key.
    EXPECT_EQ(sr::nearest_word("lit", kKeys), "light");
    EXPECT_EQ(sr::nearest_word("--wrfrm", kOptions), "--wireframe");  // four letters left out
    EXPECT_EQ(sr::nearest_word("--sttsjn", kOptions), "--stats-json");  // --stats is shorter
    // Within the edit allowance the distance decides first.
    EXPECT_EQ(sr::nearest_word("--sts", kOptions), "--stats");
    // Too few letters to tell ("--sz"), or more left out than the word has letters
    // ("amt": ambient has 4 more; "--tds": --threads 4 more): no guess.
    EXPECT_EQ(sr::nearest_word("--sz", kOptions), "");
    EXPECT_EQ(sr::nearest_word("amt", kKeys), "");
    EXPECT_EQ(sr::nearest_word("--tds", kOptions), "");
    // Held by two: no guess.
    EXPECT_EQ(sr::nearest_word("alp", {"alphab", "alphac"}), "");
    EXPECT_EQ(sr::nearest_word("alpb", {"alphab", "alphac"}), "alphab");
}

TEST(Suggest, DidYouMeanWording) {
    EXPECT_EQ(sr::did_you_mean("--wire", kOptions), " (did you mean '--wireframe'?)");
    EXPECT_EQ(sr::did_you_mean("--nothing-like-it", kOptions), "");
}

}  // namespace
