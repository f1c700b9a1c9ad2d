#!/usr/bin/env bash
# README command 2: install, build, run every test (Release build, then again under
# AddressSanitizer + UndefinedBehaviorSanitizer).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
jobs=$(nproc)
(cd build && ctest --output-on-failure -j"$jobs")
if [ "${SR_SKIP_SANITIZERS:-0}" != 1 ]; then
  SR_SANITIZE=1 scripts/build.sh
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/../tests/lsan.supp" \
     UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs")
fi
