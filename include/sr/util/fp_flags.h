#pragma once
/// The floating-point exceptions a render raised: FE_INVALID (a NaN was made), FE_DIVBYZERO
/// and FE_OVERFLOW (an infinity was made). The renderers are written to raise none of them
/// on any input the parser accepts; `--stats` reports them (`fp.*`) and the tests require
/// them to be 0, so a NaN or infinity anywhere in the computation — not only in the output
/// — is caught. The flags are sticky per thread: the workers of a parallel_for inside a
/// watch report theirs to that watch (sr/util/parallel.h), so two renders in one process,
/// each watched on its own thread, keep their flags apart.
#include <atomic>
#include <cfenv>

#include <fenv.h>  // feenableexcept, fegetexcept (glibc)

namespace sr {

constexpr int kFpWatched = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

/// One watch: what its thread and the workers that served it raised.
struct FpWatch {
    std::atomic<int> raised{0};
    int traps = 0;  ///< the exceptions that stop the program (SR_FP_TRAP=1), for the workers to set too
};

/// The watch that covers the calling thread (null outside any).
FpWatch* current_fp_watch();
/// Makes `w` the calling thread's watch; returns the previous one.
FpWatch* set_fp_watch(FpWatch* w);

/// Runs fn() and returns the watched floating-point exceptions it raised, on this thread and
/// on the workers of any parallel_for inside it.
/// With SR_FP_TRAP=1 in the environment the first one stops the program with SIGFPE
/// instead (on the workers too), to find it in a debugger.
/// The trap covers fn() only: the environment is restored after it, so code outside
/// (the image writer, the sanitizers' exit checks) runs as usual.
template <class Fn>
int watch_fp(Fn&& fn);

/// Whether SR_FP_TRAP=1 is set.
bool fp_trap_requested();

template <class Fn>
int watch_fp(Fn&& fn) {
    std::fenv_t saved;
    std::fegetenv(&saved);
    FpWatch watch;
    if (fp_trap_requested()) {
        feenableexcept(kFpWatched);
        watch.traps = kFpWatched;
    }
    std::feclearexcept(kFpWatched);
    FpWatch* outer = set_fp_watch(&watch);
    struct Restore {
        std::fenv_t& env;
        FpWatch* outer;
        ~Restore() {  // also when fn throws
            set_fp_watch(outer);
            std::fesetenv(&env);
        }
    } restore{saved, outer};
    fn();
    return std::fetestexcept(kFpWatched) | watch.raised.load();
}

}  // namespace sr
