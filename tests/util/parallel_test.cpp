// The worker pool: every item once, whatever the thread count; exceptions and
// floating-point flags brought back to the caller; loops inside loops, and loops from two
// threads at once, run without interfering.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sr/util/fp_flags.h"
#include "sr/util/parallel.h"

namespace {

TEST(Parallel, EveryItemOnceOnTheWorkersAsked) {
    for (int threads : {1, 2, 3, 8}) {
        std::vector<std::atomic<int>> hits(1000);
        std::vector<std::atomic<int>> by_worker(threads);
        sr::parallel_for(1000, threads, [&](int i, int w) {
            ASSERT_GE(w, 0);
            ASSERT_LT(w, threads);
            hits[i].fetch_add(1);
            by_worker[w].fetch_add(1);
        });
        for (const auto& h : hits) EXPECT_EQ(h.load(), 1) << threads;
        int total = 0;
        for (const auto& b : by_worker) total += b.load();
        EXPECT_EQ(total, 1000);
    }
    int calls = 0;
    sr::parallel_for(0, 4, [&](int, int) { ++calls; });
    EXPECT_EQ(calls, 0);
}

TEST(Parallel, TheWorkersAreKept) {
    // Many loops in a row reuse the same threads: each sees only ids below the thread count.
    std::atomic<int> items{0};
    for (int loop = 0; loop < 2000; ++loop) sr::parallel_for(4, 2, [&](int, int) { items.fetch_add(1); });
    EXPECT_EQ(items.load(), 8000);
}

TEST(Parallel, AnExceptionReachesTheCaller) {
    // Items taken once item 10 has thrown take a millisecond each, so the other worker
    // cannot run through the whole loop before the pool stops handing items out (on a busy
    // machine the throwing thread may wait a while to be scheduled again).
    std::atomic<int> started{0};
    std::atomic<bool> thrown{false};
    EXPECT_THROW(sr::parallel_for(100000, 2,
                                  [&](int i, int) {
                                      started.fetch_add(1);
                                      if (i == 10) {
                                          thrown = true;
                                          throw std::runtime_error("item 10");
                                      }
                                      if (thrown) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                                  }),
                 std::runtime_error);
    EXPECT_LT(started.load(), 100000);  // what was not started is skipped
    // The pool still works afterwards.
    std::atomic<int> after{0};
    sr::parallel_for(50, 2, [&](int, int) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 50);
}

TEST(Parallel, LoopsInsideItemsRunInline) {
    std::atomic<int> inner{0};
    sr::parallel_for(8, 2, [&](int, int) {
        sr::parallel_for(10, 2, [&](int, int w) {
            EXPECT_EQ(w, 0);
            inner.fetch_add(1);
        });
    });
    EXPECT_EQ(inner.load(), 80);
}

volatile double zero = 0.0;

TEST(Parallel, FloatingPointFlagsOfWorkersReachTheirWatch) {
    // This test makes a NaN on purpose: the suite's SR_FP_TRAP=1 would stop at it.
    const char* trap = std::getenv("SR_FP_TRAP");
    const std::string saved = trap ? trap : "";
    ::unsetenv("SR_FP_TRAP");
    // A NaN made on a pool worker is reported to the watch that ran the loop.
    const int raised = sr::watch_fp([&] {
        sr::parallel_for(64, 2, [&](int, int w) {
            if (w == 1) {
                volatile double nan = zero / zero;
                (void)nan;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        });
    });
    EXPECT_TRUE(raised & FE_INVALID);
    // A clean loop afterwards reports nothing: the flags stayed with that watch.
    const int clean = sr::watch_fp([&] { sr::parallel_for(64, 2, [&](int i, int) { volatile double x = i * 2.0; (void)x; }); });
    EXPECT_EQ(clean, 0);
    if (!saved.empty()) ::setenv("SR_FP_TRAP", saved.c_str(), 1);
}

TEST(Parallel, TwoThreadsLoopingAtOnce) {
    std::atomic<int> a{0}, b{0};
    std::thread other([&] {
        for (int k = 0; k < 200; ++k) sr::parallel_for(50, 2, [&](int, int) { a.fetch_add(1); });
    });
    for (int k = 0; k < 200; ++k) sr::parallel_for(50, 2, [&](int, int) { b.fetch_add(1); });
    other.join();
    EXPECT_EQ(a.load(), 10000);
    EXPECT_EQ(b.load(), 10000);
}

}  // namespace
