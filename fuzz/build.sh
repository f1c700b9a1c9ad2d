#!/usr/bin/env bash
# Builds the libFuzzer targets (libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer)
# straight from the library's sources, one source at a time:
#   parse_fuzzer  the object-file parser and flatten, the user-file parser (needs GLM)
#   input_fuzzer  load_scene on object, mesh (OBJ, PLY, STL) and user files (needs GLM and
#                 Assimp, which is linked as installed: its own code is not instrumented)
# Usage: fuzz/build.sh [FOLDER]   (default: build-fuzz; objects go to FOLDER/obj)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/build-fuzz}"
mkdir -p "$out/obj"
CXX="${CXX:-clang++}"
flags=(-std=c++20 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
       -fno-sanitize-recover=undefined -DSR_HAVE_ASSIMP -I"$root/include")
link=(-fsanitize=fuzzer,address,undefined)

# What load_scene needs; the parse_fuzzer needs all but the last line, and Assimp through
# mesh_import (the user-file parser asks whether a file looks like an object file).
sources=(util/error util/memory util/suggest util/big_array file/lexer file/vertex_index file/parser file/library file/user_file file/input
         file/mesh_import geometry/flatten geometry/placed_scene geometry/polygon_shape geometry/vertex_normals
         file/obj_reader file/stl_reader file/ply_reader file/read_objects app/load)
objects=()
for s in "${sources[@]}"; do
  o="$out/obj/${s//\//_}.o"
  "$CXX" "${flags[@]}" -c "$root/src/$s.cpp" -o "$o"
  objects+=("$o")
done
cat "$root/fuzz/scene.dict" "$root/fuzz/mesh.dict" >"$out/input.dict"  # libFuzzer takes one -dict
for t in parse_fuzzer input_fuzzer; do
  "$CXX" "${flags[@]}" -c "$root/fuzz/$t.cpp" -o "$out/obj/$t.o"
  "$CXX" "${link[@]}" "$out/obj/$t.o" "${objects[@]}" -lassimp -o "$out/$t"
  echo "built $out/$t"
done
