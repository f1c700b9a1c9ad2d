// The vertex names of one definition: the usual V<n> through the table, any other name
// through the map, each name found where it was put whatever came after.
#include <gtest/gtest.h>

#include "sr/file/vertex_index.h"

namespace {

using sr::VertexIndex;

TEST(VertexIndex, NumberOnlyOfTheUsualForm) {
    EXPECT_EQ(VertexIndex::number("V1"), 1u);
    EXPECT_EQ(VertexIndex::number("V98131"), 98131u);
    EXPECT_EQ(VertexIndex::number("V999999999"), 999999999u);
    EXPECT_EQ(VertexIndex::number("V1000000000"), 0u);  // 10 digits: the map's
    EXPECT_EQ(VertexIndex::number("V0"), 0u);
    EXPECT_EQ(VertexIndex::number("V05"), 0u);  // not V5
    EXPECT_EQ(VertexIndex::number("V"), 0u);
    EXPECT_EQ(VertexIndex::number("Vtop"), 0u);
    EXPECT_EQ(VertexIndex::number("V3_7"), 0u);
    EXPECT_EQ(VertexIndex::number("v3"), 0u);
}

TEST(VertexIndex, UsualAndOtherNamesApart) {
    VertexIndex ix;
    EXPECT_TRUE(ix.add("V1", 0));
    EXPECT_TRUE(ix.add("V05", 1));
    EXPECT_TRUE(ix.add("V5", 2));
    EXPECT_TRUE(ix.add("Vtop", 3));
    EXPECT_EQ(ix.find("V1"), 0u);
    EXPECT_EQ(ix.find("V05"), 1u);
    EXPECT_EQ(ix.find("V5"), 2u);
    EXPECT_EQ(ix.find("Vtop"), 3u);
    EXPECT_FALSE(ix.find("V2"));
    EXPECT_FALSE(ix.find("V50"));
    EXPECT_FALSE(ix.add("V5", 4));  // already there: nothing changes
    EXPECT_FALSE(ix.add("Vtop", 4));
    EXPECT_EQ(ix.find("V5"), 2u);
}

TEST(VertexIndex, LargeNumberAmongFewNamesStillFoundOnceTheTableGrows) {
    VertexIndex ix;
    EXPECT_TRUE(ix.add("V900000", 0));  // beyond the table for one name: in the map
    for (std::uint32_t v = 1; v <= 500000; ++v) ASSERT_TRUE(ix.add(std::string("V").append(std::to_string(v)), v));
    EXPECT_EQ(ix.find("V900000"), 0u);
    EXPECT_FALSE(ix.add("V900000", 7));
    EXPECT_EQ(ix.find("V1"), 1u);
    EXPECT_EQ(ix.find("V500000"), 500000u);
    EXPECT_FALSE(ix.find("V500001"));
}

TEST(VertexIndex, ClearForgetsEveryName) {
    VertexIndex ix;
    ix.add("V1", 0);
    ix.add("Va", 1);
    ix.clear();
    EXPECT_FALSE(ix.find("V1"));
    EXPECT_FALSE(ix.find("Va"));
    EXPECT_TRUE(ix.add("V1", 5));
    EXPECT_EQ(ix.find("V1"), 5u);
}

}  // namespace
