#!/usr/bin/env bash
# Installs the build into a scratch prefix, builds a consumer project against the
# installed CMake package, runs it, and runs an installed program.
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/softgra" && test -x "$tmp/prefix/bin/raca" && test -x "$tmp/prefix/bin/sphere"
test -x "$tmp/prefix/bin/scene2obj" && test -x "$tmp/prefix/bin/scene2pov"
# Every document a program's --help names is installed.
for p in softgra raca check donut cylinder sphere lathe import lint scene2obj scene2pov compare-renderers; do
  for d in $("$tmp/prefix/bin/$p" --help | grep -o 'docs/[a-z_-]*\.md' | sort -u); do
    test -f "$tmp/prefix/share/doc/softgra_raca/${d#docs/}" || { echo "install: $p --help names $d, not installed" >&2; exit 1; }
  done
done
test -f "$tmp/prefix/include/sr/geometry/scene.h"
# The command-line headers (CLI11) are the programs' own, not part of the package.
test ! -e "$tmp/prefix/include/sr/app/cli.h" && test ! -e "$tmp/prefix/include/sr/app/command_line.h"
test -f "$tmp/prefix/share/softgra_raca/scenes/default/scene.obj"
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
cmake --build "$tmp/consumer" >/dev/null
# The images depend on -ffp-contract=off (no fused multiply-adds in the inline camera and
# shading code of the installed headers): the package must hand it to its consumers.
grep -q -- "-ffp-contract=off" "$tmp/consumer/compile_commands.json" ||
  { echo "install: the consumer was not compiled with -ffp-contract=off" >&2; exit 1; }
"$tmp/consumer/consumer"
"$tmp/prefix/bin/softgra" "$tmp/prefix/share/softgra_raca/scenes/default/scene.obj" \
  "$tmp/prefix/share/softgra_raca/scenes/default/user.txt" -o "$tmp/out.png" --size 32 24 --quiet
test -s "$tmp/out.png"
echo "install: ok"
