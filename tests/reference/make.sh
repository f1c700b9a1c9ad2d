#!/usr/bin/env bash
# Renders the cases of tests/reference/cases.txt with the programs of BUILD_DIR and prints,
# per case, the 64-bit fingerprint of its float image (what the test compares: the renderers'
# exact output, not its 8-bit rounding). Run it to record tests/reference/hashes.txt:
#   tests/reference/make.sh BUILD_DIR HASHER > tests/reference/hashes.txt
# where HASHER is a current build's bin/sr-image-hash (older builds lack it; the images
# they write as .exr are hashed the same way).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$1 hasher=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$here/../../bench/make-scenes.sh" "$build" "$work/bench" > /dev/null
"$here/../../scenes/generate.sh" "$build" "$work/figs" > /dev/null
echo "# hashes of the float images of tests/reference/cases.txt, by tests/reference/make.sh"
n=0
while read -r scene renderer options; do
  case $scene in ''|'#'*) continue ;; esac
  dir=$work/bench/$scene
  [ -d "$dir" ] || dir=$work/figs/$scene
  n=$((n + 1))
  # shellcheck disable=SC2086
  "$build/bin/$renderer" "$dir/scene.obj" "$dir/user.txt" -o "$work/$n.exr" --size 160 120 --threads 2 --quiet $options
  echo "$scene $renderer $options = $("$hasher" "$work/$n.exr")"
done < "$here/cases.txt"
