#include "sr/util/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sr {

Progress::Progress(std::string label, std::uint64_t total, bool enabled)
    : label_(std::move(label)), total_(total ? total : 1), active_(enabled && ::isatty(2)),
      start_(std::chrono::steady_clock::now()) {
    if (active_) thread_ = std::thread([this] { run(); });
}

Progress::~Progress() {
    if (!active_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    print();  // the last state (100 % when the work finished), then the line is cleared
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
}

void Progress::print() const {
    const double f = std::min(1.0, static_cast<double>(done_.load(std::memory_order_relaxed)) / static_cast<double>(total_));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = f > 0 ? elapsed * (1 - f) / f : 0;
    std::fprintf(stderr, "\r%s: %5.1f%%  elapsed %.1f s  left %.1f s\033[K", label_.c_str(), 100 * f, elapsed, left);
    std::fflush(stderr);
}

void Progress::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    print();
    while (!cv_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; })) print();
}

}  // namespace sr
