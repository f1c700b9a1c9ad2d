#pragma once
/// Work split across threads. One pool of worker threads, started when first needed and
/// kept for the life of the process, serves every parallel phase of both renderers: no
/// thread is started or joined per loop. Items are handed out in order from a shared
/// counter, so a worker whose core is taken away simply takes fewer; each item must write
/// only its own output, so the result does not depend on the thread count.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <type_traits>

namespace sr {

/// The thread count to use for a `--threads` value (0: all cores).
inline int resolve_threads(int requested) {
    if (requested > 0) return requested;
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace detail {
using ItemFn = void (*)(void* context, int item, int worker);
/// Runs fn(context, item, worker) for item in [0, count) on the calling thread (worker 0)
/// and up to threads − 1 pool workers; rethrows the first exception an item threw (the
/// items not yet started are then skipped).
void run_parallel(int count, int threads, ItemFn fn, void* context);
}  // namespace detail

/// Calls fn(item, worker) for item in [0, count) on `threads` threads (worker in
/// [0, threads), worker 0 the calling thread). Called from inside an item, or while another
/// thread's loop holds the pool, it runs on the calling thread alone.
template <class Fn>
void parallel_for(int count, int threads, Fn&& fn) {
    using F = std::remove_reference_t<Fn>;
    detail::run_parallel(
        count, std::max(1, std::min(threads, count)),
        [](void* context, int item, int worker) { (*static_cast<F*>(context))(item, worker); },
        const_cast<void*>(static_cast<const void*>(&fn)));
}

/// Calls fn(begin, end, chunk, worker) for the chunks [begin, end) of [0, count), each of
/// `chunk` indices (the last may be shorter), numbered in order, on `threads` threads as
/// parallel_for does. The chunks depend on count and chunk alone, so anything made per
/// chunk and merged in chunk order is the same at any thread count.
template <class Fn>
void parallel_chunks(std::size_t count, std::size_t chunk, int threads, Fn&& fn) {
    const std::size_t chunks = (count + chunk - 1) / chunk;
    parallel_for(static_cast<int>(chunks), threads, [&](int c, int worker) {
        const std::size_t begin = static_cast<std::size_t>(c) * chunk;
        fn(begin, std::min(count, begin + chunk), c, worker);
    });
}

}  // namespace sr
