#!/usr/bin/env bash
# The libraries are layers (docs/architecture.md): util < file < geometry < the renderers
# (softgra, raca: neither uses the other) < app. Fails when a header or source of one layer
# includes a header of a layer above it. Usage: tests/layers_test.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
rank() {
  case $1 in
    util) echo 0 ;; file) echo 1 ;; geometry) echo 2 ;; softgra | raca) echo 3 ;; *) echo 4 ;;
  esac
}
bad=0
for dir in include/sr/* src/*; do
  [ -d "$dir" ] || continue
  layer=${dir##*/}
  own=$(rank "$layer")
  [ "$own" -lt 4 ] || continue  # the application layer may use every layer
  while IFS=: read -r file line text; do
    used=$(sed -n 's|.*#include "sr/\([a-z_]*\)/.*|\1|p' <<<"$text")
    [ -n "$used" ] || continue
    if [ "$(rank "$used")" -gt "$own" ] || { [ "$own" -eq 3 ] && [ "$used" != "$layer" ] && [ "$(rank "$used")" -eq 3 ]; }; then
      echo "$file:$line: layer '$layer' includes a header of layer '$used':$text" >&2
      bad=1
    fi
  done < <(grep -rn '#include "sr/' "$dir" || true)
done
if [ "$bad" -ne 0 ]; then
  echo "layers: a lower layer includes a higher one (see docs/architecture.md)" >&2
  exit 1
fi
echo "layers: ok"
