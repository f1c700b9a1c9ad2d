#!/usr/bin/env bash
# Renders one image as tiles farmed out by GNU parallel, then merges them with oiiotool.
#
#   scripts/render-tiles.sh RENDERER SCENE USER OUT WIDTH HEIGHT TILE [renderer options...]
#
# RENDERER is softgra or raca (a path, or a name on PATH); each tile is one run with
# `--size WIDTH HEIGHT --crop X0 Y0 X1 Y1`, so the merged image equals a full render bit
# for bit. TILE is the tile side in pixels. GNU parallel reads more of its own options
# from $PARALLEL, e.g. PARALLEL="--sshlogin 2/host1,2/host2" to run on other machines
# that see the same paths. JOBS (default: the number of cores) sets how many run at once;
# KEEP_TILES=1 keeps the tile images beside OUT. See docs/tiles.md.
set -euo pipefail
if (($# < 7)); then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
renderer=$1 scene=$2 user=$3 out=$4 width=$5 height=$6 tile=$7
shift 7
for n in "$width" "$height" "$tile"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "render-tiles: error: '$n' is not a positive whole number" >&2; exit 2; }
done
command -v "$renderer" >/dev/null || { echo "render-tiles: error: renderer '$renderer' not found (give softgra or raca, a path or a name on PATH)" >&2; exit 2; }
out_dir=$(dirname "$out")
[ -d "$out_dir" ] || { echo "render-tiles: error: output folder '$out_dir' does not exist" >&2; exit 1; }
[ -w "$out_dir" ] || { echo "render-tiles: error: cannot write in the output folder '$out_dir'" >&2; exit 1; }
command -v parallel >/dev/null || { echo "render-tiles: error: GNU parallel is not installed" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "render-tiles: error: oiiotool is not installed" >&2; exit 1; }

ext=${out##*.}
tiles=$(mktemp -d "$(dirname "$out")/.tiles.XXXXXX")
[[ ${KEEP_TILES:-0} == 1 ]] || trap 'rm -rf "$tiles"' EXIT

# One line per tile: X0 Y0 X1 Y1, row by row.
for ((y = 0; y < height; y += tile)); do
  for ((x = 0; x < width; x += tile)); do
    echo "$x $y $((x + tile < width ? x + tile : width)) $((y + tile < height ? y + tile : height))"
  done
done >"$tiles/list"

# Each tile single-threaded: the parallelism is across tiles (and machines).
parallel -q --halt now,fail=1 --colsep ' ' -j "${JOBS:-0}" \
  "$renderer" "$scene" "$user" -o "$tiles/tile-{1}-{2}.$ext" --size "$width" "$height" \
  --crop {1} {2} {3} {4} --threads 1 --quiet "$@" :::: "$tiles/list"

# Paste each tile at its place on a blank canvas with the tiles' channel count, and keep
# the renderer's sample type (8-bit, or float for .exr/.hdr/.pfm).
first=$tiles/tile-0-0.$ext
channels=$(oiiotool "$first" --echo "{TOP.nchannels}" | tail -n 1)
case ${ext,,} in exr | hdr | pfm) type=float ;; *) type=uint8 ;; esac
args=(--create "${width}x${height}" "$channels")
while read -r x0 y0 _ _; do
  args+=("$tiles/tile-$x0-$y0.$ext" --swap --paste "+$x0+$y0")
done <"$tiles/list"
oiiotool "${args[@]}" -d "$type" -o "$out"
echo "wrote $out ($(wc -l <"$tiles/list") tiles of ${tile}x${tile})"
