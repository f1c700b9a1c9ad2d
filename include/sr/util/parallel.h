#pragma once
/// Work split across threads: items handed out in order from a shared counter. Each item
/// must write only its own output, so the result does not depend on the thread count.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sr/util/fp_flags.h"

namespace sr {

/// The thread count to use for a `--threads` value (0: all cores).
inline int resolve_threads(int requested) {
    if (requested > 0) return requested;
    return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls fn(item, worker) for item in [0, count) on `threads` workers (worker in [0, threads)).
template <class Fn>
void parallel_for(int count, int threads, Fn&& fn) {
    threads = std::max(1, std::min(threads, count));
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&](int worker) {
        // This thread's floating-point flags are set aside, then what fn raised is collected.
        const int before = std::fetestexcept(kFpWatched);
        std::feclearexcept(kFpWatched);
        try {
            for (int i; (i = next.fetch_add(1)) < count;) fn(i, worker);
            fp_raised_by_workers |= std::fetestexcept(kFpWatched);
            std::feclearexcept(kFpWatched);
            std::feraiseexcept(before);
        } catch (...) {
            std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
            next = count;
        }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace sr
