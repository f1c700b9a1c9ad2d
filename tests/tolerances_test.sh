#!/usr/bin/env bash
# Every tolerance is named in include/sr/util/numerics.h, with its reason (docs/numerics.md):
# fails when a source or header elsewhere writes a small literal (1e-N, or a multiple of
# the machine epsilon) in code, outside comments. scene2pov's literals are POV-Ray source
# text it writes, not arithmetic of ours. Usage: tests/tolerances_test.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
found=$(grep -rnE '[0-9.]e-[0-9]+|epsilon\(\)' src include --include=*.cpp --include=*.h |
  grep -v '^include/sr/util/numerics.h:' | grep -v '^src/tools/scene2pov/' |
  sed -E 's#//.*$##' | grep -E '[0-9.]e-[0-9]+|epsilon\(\)' || true)
if [ -n "$found" ]; then
  echo "tolerances written outside include/sr/util/numerics.h (name them there):" >&2
  echo "$found" >&2
  exit 1
fi
