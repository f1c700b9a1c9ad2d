#!/usr/bin/env bash
# Installs the build into a scratch prefix, builds a consumer project against the
# installed CMake package, runs it, and runs an installed program.
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/softgra" && test -x "$tmp/prefix/bin/raca" && test -x "$tmp/prefix/bin/sphere"
test -f "$tmp/prefix/include/sr/scene/scene.h"
test -f "$tmp/prefix/share/softgra_raca/scenes/default/scene.obj"
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
"$tmp/consumer/consumer"
"$tmp/prefix/bin/softgra" "$tmp/prefix/share/softgra_raca/scenes/default/scene.obj" \
  "$tmp/prefix/share/softgra_raca/scenes/default/user.txt" -o "$tmp/out.png" --size 32 24 --quiet
test -s "$tmp/out.png"
echo "install: ok"
