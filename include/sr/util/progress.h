#pragma once
/// A progress line on stderr while a render runs, only when stderr is a terminal.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace sr {

class Progress {
public:
    /// `total` units of work; `enabled` false (or stderr not a terminal) makes it silent.
    Progress(std::string label, std::uint64_t total, bool enabled);
    ~Progress();
    void advance(std::uint64_t units = 1) { done_.fetch_add(units, std::memory_order_relaxed); }

private:
    void run();
    void print() const;
    std::string label_;
    std::uint64_t total_;
    std::atomic<std::uint64_t> done_{0};
    bool active_;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    std::condition_variable cv_;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace sr
