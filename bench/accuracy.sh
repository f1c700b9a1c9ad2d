#!/usr/bin/env bash
# bench/accuracy.sh [BUILD_DIR]: measures error against run time for every method on the
# accuracy scenes and regenerates docs/accuracy-table.md, docs/accuracy.dat and
# docs/accuracy.png (gnuplot). docs/accuracy.md explains them. Takes about 10 minutes on
# 2 cores. Scenes: the Figure 4 still life, the Figure 5 glasses, the Figure 6 ray-casting example, the 100k-
# polygon benchmark scene, and a fine checkerboard seen at a grazing angle.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/bin
work=$build/accuracy
size=(${SR_ACCURACY_SIZE:-256 192})
mkdir -p "$work"
command -v gnuplot >/dev/null || { [ "$(id -u)" -eq 0 ] && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gnuplot-nox; }

scenes/generate.sh "$build" "$work/figs" >/dev/null
bench/make-scenes.sh "$build" "$work/bench" >/dev/null
# Thin, high-contrast detail: a 96 x 96 checkerboard of 0.1 squares seen from just above it.
mkdir -p "$work/grazing"
"$bin/check" 96 96 0.1 --name floor > "$work/grazing/floor.obj"
printf 'include "floor.obj";\ndefine scene\n  call floor;\ndefend;\n' > "$work/grazing/scene.obj"
printf 'eye 0 0.35 4.6\nlook 0 0 -2\nfov 40\nlight 2 3 4 0.8\nlight -3 2 -2 0.4\nambient 0.15\n' > "$work/grazing/user.txt"

table=docs/accuracy-table.md data=docs/accuracy.dat
{
  echo "| scene | method | time (ms) | RMSE | PSNR (dB) | max error |"
  echo "|---|---|---:|---:|---:|---:|"
} > "$table"
: > "$data"
run() {  # run LABEL DIR
  "$bin/sr-accuracy" "$1" "$2/scene.obj" "$2/user.txt" --size "${size[@]}" --runs 3 --table "$table" --data "$data"
}
run "fig4 still life" "$work/figs/fig4"
run "fig5 glasses" "$work/figs/fig5"
run "fig6 ray casting" "$work/figs/fig6"
run "100k polygons" "$work/bench/100k"
run "grazing checkerboard" "$work/grazing"

gnuplot <<'GP'
set terminal pngcairo size 1200,1350 font ",10"
set output "docs/accuracy.png"
set datafile separator whitespace
set logscale xy
set xlabel "run time (s)"
set ylabel "RMSE against the reference"
set grid
set key bottom left font ",8"
set multiplot layout 3,2
scenes = "'fig4 still life' 'fig5 glasses' 'fig6 ray casting' '100k polygons' 'grazing checkerboard'"
families = "'softgra flat' 'softgra gouraud' 'softgra phong' 'softgra gouraud perspective' 'softgra phong perspective' 'softgra phong NxN' 'raca' 'raca adaptive' 'raca adaptive deep' 'raca grid' 'raca refine'"
do for [s in "fig4_still_life fig5_glasses fig6_ray_casting 100k_polygons grazing_checkerboard"] {
  label = s; label = system("echo '".s."' | tr _ ' '")
  set title label
  plot for [f=1:11] "docs/accuracy.dat" using ((strcol(1) eq label && strcol(2) eq word(families, f)) ? $4 : 1/0):5 \
       with linespoints pt f title word(families, f)
}
unset multiplot
GP
echo "wrote $table, $data, docs/accuracy.png"
