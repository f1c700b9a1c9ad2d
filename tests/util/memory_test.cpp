// The memory budget's control-group limit, read from a cgroup tree made in a folder.
#include <gtest/gtest.h>

#include <filesystem>

#include "sr/util/memory.h"
#include "support/test_support.h"

namespace {

TEST(MemoryBudget, TheControlGroupsLimitIsRead) {
    srtest::TempDir dir;
    const std::string root = dir.path();
    std::filesystem::create_directories(root + "/user.slice/job");
    std::filesystem::create_directories(root + "/memory/batch");
    dir.write("user.slice/job/memory.max", "536870912\n");
    dir.write("memory/batch/memory.limit_in_bytes", "268435456\n");
    // cgroup v2: "0::/PATH".
    EXPECT_EQ(sr::cgroup_memory_limit("0::/user.slice/job\n", root), 536870912u);
    // cgroup v1: the memory controller's line, among others.
    EXPECT_EQ(sr::cgroup_memory_limit("12:cpu,cpuacct:/batch\n4:memory:/batch\n", root), 268435456u);
    // No limit: "max", a group without the file, or no group at all.
    dir.write("user.slice/memory.max", "max\n");
    EXPECT_EQ(sr::cgroup_memory_limit("0::/user.slice\n", root), 0u);
    EXPECT_EQ(sr::cgroup_memory_limit("0::/elsewhere\n", root), 0u);
    EXPECT_EQ(sr::cgroup_memory_limit("", root), 0u);
    // The budget never exceeds the machine's memory.
    EXPECT_LE(sr::memory_budget(), sr::physical_memory());
}

}  // namespace
