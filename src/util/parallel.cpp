#include "sr/util/parallel.h"

#include <atomic>
#include <cfenv>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "sr/util/fp_flags.h"

namespace sr {

namespace {
thread_local FpWatch* watch_of_thread = nullptr;
}

FpWatch* current_fp_watch() { return watch_of_thread; }

FpWatch* set_fp_watch(FpWatch* w) {
    FpWatch* old = watch_of_thread;
    watch_of_thread = w;
    return old;
}

bool fp_trap_requested() {
    const char* trap = std::getenv("SR_FP_TRAP");
    return trap && trap[0] == '1';
}

namespace detail {

namespace {

thread_local bool inside_item = false;  // a loop started from an item runs inline

/// One loop being run.
struct Job {
    ItemFn fn;
    void* context;
    int count;
    std::atomic<int> next{0};
    std::atomic<int> raised{0};  // floating-point exceptions the pool's workers raised
    int traps = 0;               // the exceptions the caller traps, for the workers to trap too
    std::mutex failure_mutex;
    std::exception_ptr failure;
};

/// Takes items of `job` until none is left. The caller's own floating-point flags stay
/// its own (its watch reads them); a pool worker hands what it raised to the job.
void work(Job& job, int worker) {
    inside_item = true;
    const bool pool_worker = worker > 0;
    if (pool_worker) {
        std::feclearexcept(kFpWatched);
        if (job.traps) feenableexcept(job.traps);
    }
    try {
        for (int i; (i = job.next.fetch_add(1, std::memory_order_relaxed)) < job.count;) job.fn(job.context, i, worker);
    } catch (...) {
        std::lock_guard<std::mutex> lock(job.failure_mutex);
        if (!job.failure) job.failure = std::current_exception();
        job.next.store(job.count, std::memory_order_relaxed);  // skip what is not started
    }
    if (pool_worker) {
        job.raised.fetch_or(std::fetestexcept(kFpWatched), std::memory_order_relaxed);
        if (job.traps) fedisableexcept(job.traps);
        std::feclearexcept(kFpWatched);
    }
    inside_item = false;
}

/// The workers: started as loops ask for them, sleeping between loops, stopped at exit.
class Pool {
public:
    ~Pool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    void run(int count, int threads, ItemFn fn, void* context) {
        Job job;
        job.fn = fn;
        job.context = context;
        job.count = count;
        FpWatch* watch = current_fp_watch();
        job.traps = watch ? watch->traps : 0;
        // One loop at a time: a second caller meanwhile runs on its own thread.
        std::unique_lock<std::mutex> one(run_mutex_, std::try_to_lock);
        if (threads <= 1 || inside_item || !one.owns_lock()) {
            work_inline(job);
            return;
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            while (static_cast<int>(threads_.size()) < threads - 1) threads_.emplace_back([this] { serve(); });
            job_ = &job;
            ++generation_;
            wanted_ = threads - 1;
            joined_ = 0;
        }
        wake_.notify_all();
        work(job, 0);
        {
            std::unique_lock<std::mutex> lock(mutex_);
            job_ = nullptr;  // no worker joins from here on
            finished_.wait(lock, [this] { return active_ == 0; });
        }
        one.unlock();
        if (watch) watch->raised.fetch_or(job.raised.load(std::memory_order_relaxed));
        if (job.failure) std::rethrow_exception(job.failure);
    }

private:
    static void work_inline(Job& job) {
        const bool was_inside = inside_item;
        work(job, 0);
        inside_item = was_inside;
        if (job.failure) std::rethrow_exception(job.failure);
    }

    void serve() {
        std::uint64_t seen = 0;
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stop_ || (job_ && generation_ != seen && joined_ < wanted_); });
            if (stop_) return;
            seen = generation_;
            Job* job = job_;
            const int worker = ++joined_;
            ++active_;
            lock.unlock();
            work(*job, worker);
            lock.lock();
            if (--active_ == 0) finished_.notify_one();
        }
    }

    std::mutex run_mutex_;  // held by the loop being run
    std::mutex mutex_;      // guards what follows
    std::condition_variable wake_, finished_;
    std::vector<std::thread> threads_;
    Job* job_ = nullptr;
    std::uint64_t generation_ = 0;
    int wanted_ = 0, joined_ = 0, active_ = 0;
    bool stop_ = false;
};

Pool& pool() {
    static Pool p;
    return p;
}

}  // namespace

void run_parallel(int count, int threads, ItemFn fn, void* context) {
    if (count <= 0) return;
    pool().run(count, threads, fn, context);
}

}  // namespace detail

}  // namespace sr
