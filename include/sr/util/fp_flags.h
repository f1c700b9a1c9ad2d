#pragma once
/// The floating-point exceptions a render raised: FE_INVALID (a NaN was made), FE_DIVBYZERO
/// and FE_OVERFLOW (an infinity was made). The renderers are written to raise none of them
/// on any input the parser accepts; `--stats` reports them (`fp.*`) and the tests require
/// them to be 0, so a NaN or infinity anywhere in the computation — not only in the output
/// — is caught. The flags are sticky per thread: parallel_for collects its workers' flags.
#include <atomic>
#include <cfenv>
#include <cstdlib>

#include <fenv.h>  // feenableexcept (glibc)

namespace sr {

constexpr int kFpWatched = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

/// The watched flags raised by parallel_for workers since the last watch_fp().
inline std::atomic<int> fp_raised_by_workers{0};

/// Runs fn() and returns the watched floating-point exceptions it raised, on this thread and
/// on the workers of any parallel_for inside it.
/// With SR_FP_TRAP=1 in the environment the first one stops the program with SIGFPE
/// instead (threads started inside inherit the trap), to find it in a debugger.
/// The trap covers fn() only: the environment is restored after it, so code outside
/// (OpenImageIO writing the image, the sanitizers' exit checks) runs as usual.
template <class Fn>
int watch_fp(Fn&& fn) {
    std::fenv_t saved;
    std::fegetenv(&saved);
    if (const char* trap = std::getenv("SR_FP_TRAP"); trap && trap[0] == '1') feenableexcept(kFpWatched);
    std::feclearexcept(kFpWatched);
    fp_raised_by_workers = 0;
    struct Restore {
        std::fenv_t& env;
        ~Restore() { std::fesetenv(&env); }  // also when fn throws
    } restore{saved};
    fn();
    return std::fetestexcept(kFpWatched) | fp_raised_by_workers.exchange(0);
}

}  // namespace sr
