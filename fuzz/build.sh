#!/usr/bin/env bash
# Builds fuzz/parse_fuzzer (libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer)
# straight from the scene library's sources; the parser and flatten need only GLM.
# Usage: fuzz/build.sh [OUTPUT]   (default: build-fuzz/parse_fuzzer)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/build-fuzz/parse_fuzzer}"
mkdir -p "$(dirname "$out")"
CXX="${CXX:-clang++}"
"$CXX" -std=c++20 -g -O1 -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" \
  "$root/fuzz/parse_fuzzer.cpp" \
  "$root/src/util/error.cpp" "$root/src/util/memory.cpp" "$root/src/file/lexer.cpp" "$root/src/file/parser.cpp" \
  "$root/src/file/library.cpp" "$root/src/geometry/flatten.cpp" "$root/src/file/user_file.cpp" \
  -o "$out"
echo "built $out"
