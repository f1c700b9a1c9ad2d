#!/usr/bin/env bash
# Renders the images of docs/images/ (softgra's shading modes, raca's antialiasing modes)
# from scenes/gallery with the programs in BUILD_DIR/bin. Usage: scripts/render-doc-images.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g=scenes/gallery
"$bin/check" 8 8 0.3 > "$tmp/check.obj"
"$bin/sphere" 0.8 12 24 orange > "$tmp/sphere.obj"
cp "$g/cube.obj" "$tmp/cube.obj"
tiles=()
for obj in cube check sphere; do
  user=$g/user.txt
  [ "$obj" = check ] && user=$g/check-user.txt
  for mode in flat gouraud phong wireframe; do
    opts=(--shading "$mode")
    [ "$mode" = wireframe ] && opts=(--wireframe)
    "$bin/softgra" "$tmp/$obj.obj" "$user" -o "$tmp/$obj-$mode.png" --quiet "${opts[@]}"
    tiles+=("$tmp/$obj-$mode.png")
  done
done
oiiotool "${tiles[@]}" --mosaic 4x3 -o docs/images/softgra-modes.png
# The crease angle: the cube (its faces share its corners) and a goblet from lathe, Phong
# without a crease (the paper's vertex normals) and with --crease 40.
"$bin/lathe" scenes/profiles/goblet.txt 32 '#D8E8F8' --name goblet > "$tmp/goblet.obj"
printf 'include "goblet.obj";\ndefine scene call goblet translate 0 -0.95 0 scale 0.9 rotate x 15; defend;\n' \
  > "$tmp/goblet-scene.obj"
for obj in cube goblet-scene; do
  "$bin/softgra" "$tmp/$obj.obj" $g/user.txt -o "$tmp/$obj-paper.png" --quiet --shading phong
  "$bin/softgra" "$tmp/$obj.obj" $g/user.txt -o "$tmp/$obj-crease.png" --quiet --shading phong --crease 40
done
oiiotool "$tmp/cube-paper.png" "$tmp/goblet-scene-paper.png" --mosaic 2x1 -o docs/images/crease-none.png
oiiotool "$tmp/cube-crease.png" "$tmp/goblet-scene-crease.png" --mosaic 2x1 -o docs/images/crease-40.png
# raca: the default scene (a cube casting two shadows), each antialiasing mode, and where
# adaptive subdivision split pixels.
s=scenes/default
for aa in none corners adaptive; do
  "$bin/raca" $s/scene.obj $s/user.txt -o "$tmp/raca-$aa.png" --size 240 180 --quiet --aa "$aa" \
    $([ "$aa" = adaptive ] && echo --aa-map "$tmp/raca-map.png")
done
oiiotool "$tmp/raca-none.png" "$tmp/raca-corners.png" "$tmp/raca-adaptive.png" "$tmp/raca-map.png" --mosaic 4x1 \
  -o docs/images/raca-aa.png
# Close-ups (4x, nearest neighbour) of the cube's top edge: where the modes differ.
for aa in none corners adaptive; do
  oiiotool "$tmp/raca-$aa.png" --cut 40x30+100+50 --resize:filter=box 160x120 -o "$tmp/zoom-$aa.png"
done
oiiotool "$tmp/zoom-none.png" "$tmp/zoom-corners.png" "$tmp/zoom-adaptive.png" --mosaic 3x1 -o docs/images/raca-aa-zoom.png
# --aa refine: the same close-up, adaptive (the paper's mean of 8) against refine at its
# default depth 3 and the 16 x 16 grid the accuracy report takes as its reference.
"$bin/raca" $s/scene.obj $s/user.txt -o "$tmp/raca-refine.png" --size 240 180 --quiet --aa refine
"$bin/raca" $s/scene.obj $s/user.txt -o "$tmp/raca-grid.png" --size 240 180 --quiet --aa grid --aa-samples 16
for aa in refine grid; do
  oiiotool "$tmp/raca-$aa.png" --cut 40x30+100+50 --resize:filter=box 160x120 -o "$tmp/zoom-$aa.png"
done
oiiotool "$tmp/zoom-adaptive.png" "$tmp/zoom-refine.png" "$tmp/zoom-grid.png" --mosaic 3x1 -o docs/images/raca-refine-zoom.png
# --normals interpolated at the shadow terminator: a coarse sphere (sphere 1 8 16) on a floor,
# lit from behind on the right, and Debian's Wuson mesh (where it is installed) lit low from
# the front, enlarged 2x about its shoulder. The -before images were rendered the same way by
# the build before shadow rays left from the lifted point (commit dd9d5dc), and are kept.
"$bin/sphere" 1 8 16 '#D8D0C0' --name ball > "$tmp/ball.obj"
cp "$g/terminator.obj" "$tmp/terminator.obj"
"$bin/raca" "$tmp/terminator.obj" $g/terminator-user.txt -o docs/images/terminator-after.png --size 320 240 --quiet \
  --normals interpolated
wuson=/usr/share/assimp/models/PLY/Wuson.ply
if [ -f "$wuson" ]; then
  "$bin/raca" "$wuson" $g/wuson-user.txt -o "$tmp/wuson.png" --size 640 480 --quiet --normals interpolated
  oiiotool "$tmp/wuson.png" --cut 200x150+260+140 --resize:filter=box 400x300 -o docs/images/wuson-after.png
fi
# softgra --interpolation: one quad reaching far from the eye, Gouraud, interpolated on the
# screen (the paper) and in space (perspective), beside raca's per-point lighting.
for m in screen perspective; do
  "$bin/softgra" $g/slanted-floor.obj $g/slanted-user.txt -o "$tmp/slanted-$m.png" --quiet --shading gouraud --interpolation "$m"
done
"$bin/raca" $g/slanted-floor.obj $g/slanted-user.txt -o "$tmp/slanted-raca.png" --quiet --no-shadows --aa grid
oiiotool "$tmp/slanted-screen.png" "$tmp/slanted-perspective.png" "$tmp/slanted-raca.png" --mosaic 3x1 \
  -o docs/images/interpolation.png
echo "wrote docs/images/softgra-modes.png, crease-none.png, crease-40.png, raca-aa.png, raca-aa-zoom.png," \
  "raca-refine-zoom.png, terminator-after.png, interpolation.png$([ -f "$wuson" ] && echo ", wuson-after.png")"
