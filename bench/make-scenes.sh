#!/usr/bin/env bash
# bench/make-scenes.sh BUILD_DIR OUT_DIR
#
# Writes the benchmark scenes of docs/performance.md: OUT_DIR/{1k,10k,100k,1m}/ each with
# scene.obj (a checkerboard floor and a grid of tessellated tori and spheres floating above
# it), user.txt (1024x768, two lights, hard shadows: shadow factor 0, which is what POV-Ray
# draws) and the generated objects the scene includes. Deterministic: the same files every
# time, made only by the project's generators (check, donut, sphere) and awk.
#
# Polygon counts (floor + objects): 1k: 100 + 9 x 96 = 964; 10k: 400 + 25 x 384 = 10,000;
# 100k: 1,600 + 100 x 984 = 100,000; 1m: 10,000 + 400 x 2,475 = 1,000,000; giga (raca
# only): 100 + 10^5 x 10^4 = 1,000,000,100 placed from 10,100 stored.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD_DIR OUT_DIR" >&2
  exit 2
fi
bin="$1/bin"
out="$2"
for tool in check donut sphere; do
  [ -x "$bin/$tool" ] || { echo "$0: $bin/$tool not found (build the project first)" >&2; exit 2; }
done

torus_colors=("#D04030" "#E0A020" "#3070C0" "#A040B0")
sphere_colors=("#40A050" "#20A0B0" "#C05080" "#B0B030")

# view FILE NAME EYE LOOK LIGHT1 LIGHT2: the benchmark user file (1024x768, two lights,
# hard shadows: shadow factor 0, which is what POV-Ray draws).
view() {
  cat > "$1" <<USER
// bench/make-scenes.sh: benchmark view of scene '$2'
eye $3
look $4
fov 50
size 1024 768
light $5 0.7
light $6 0.5 #FFE8C8
ambient 0.1
kd 0.7
ks 0.3
gloss 20
shadow 0
background #283040
USER
}

# level NAME FLOOR_N GRID TORUS_NU TORUS_NV SPHERE_NLAT SPHERE_NLON
level() {
  local name=$1 nf=$2 g=$3 nu=$4 nv=$5 nlat=$6 nlon=$7
  local dir="$out/$name"
  mkdir -p "$dir"
  # The floor spans [-12, 12] in x and z; the objects sit on a g x g grid over [-10, 10].
  local size s
  size=$(awk -v n="$nf" 'BEGIN { printf "%.10g", 24 / n }')
  s=$(awk -v g="$g" 'BEGIN { printf "%.10g", 20 / g }')
  "$bin/check" "$nf" "$nf" "$size" "#E8E8E0" "#505868" --name floor > "$dir/floor.obj"
  local k
  for k in 0 1 2 3; do
    "$bin/donut" "$(awk -v s="$s" 'BEGIN { printf "%.10g", 0.3 * s }')" \
                 "$(awk -v s="$s" 'BEGIN { printf "%.10g", 0.1 * s }')" \
                 "$nu" "$nv" "${torus_colors[$k]}" --name "torus$k" > "$dir/torus$k.obj"
    "$bin/sphere" "$(awk -v s="$s" 'BEGIN { printf "%.10g", 0.35 * s }')" \
                  "$nlat" "$nlon" "${sphere_colors[$k]}" --name "ball$k" > "$dir/ball$k.obj"
  done
  {
    echo "// bench/make-scenes.sh: benchmark scene '$name'"
    echo "include \"floor.obj\";"
    for k in 0 1 2 3; do echo "include \"torus$k.obj\";"; echo "include \"ball$k.obj\";"; done
    echo "define scene"
    echo "  call floor;"
    # Cell (i, j): a sphere where i + j is even, else a torus tilted by angles that vary
    # from cell to cell; both float above the floor so that they cast shadows on it.
    awk -v g="$g" -v s="$s" 'BEGIN {
      for (j = 0; j < g; ++j) for (i = 0; i < g; ++i) {
        c = i + j * g;
        x = -10 + s * (i + 0.5); z = -10 + s * (j + 0.5);
        if ((i + j) % 2 == 0)
          printf "  call ball%d translate %.6f %.6f %.6f;\n", (nb++) % 4, x, 0.6 * s, z;
        else
          printf "  call torus%d rotate x %d rotate y %d translate %.6f %.6f %.6f;\n",
                 (nt++) % 4, 20 + (c * 53) % 70, (c * 37) % 180, x, 0.55 * s, z;
      }
    }'
    echo "defend;"
  } > "$dir/scene.obj"
  view "$dir/user.txt" "$name" "0 12 21" "0 0.5 -0.5" "-14 24 16" "18 16 4"
}

level 1k   10  3 12  8  8 12
level 10k  20  5 24 16 16 24
level 100k 40 10 41 24 24 41
level 1m  100 20 55 45 45 55

# giga: 10^9 polygons placed from 10,100 stored: a ball of 10^4 polygons placed 10^5 times
# (rows of 10, tiles of 10 rows, fields of 10 x 10 tiles, 5 x 2 fields) over a floor.
# Flattened it would take some 120 GB; raca keeps the copies as matrices.
giga() {
  local dir="$out/giga"
  mkdir -p "$dir"
  "$bin/sphere" 0.4 100 100 "#40A050" --name ball > "$dir/ball.obj"
  "$bin/check" 10 10 100 "#E8E8E0" "#505868" --name floor > "$dir/floor.obj"
  {
    echo "// bench/make-scenes.sh: benchmark scene 'giga' (10^9 placed polygons)"
    echo 'include "ball.obj";'
    echo 'include "floor.obj";'
    echo 'define row'; for i in 0 1 2 3 4 5 6 7 8 9; do echo "  call ball translate $i 0 0;"; done; echo 'defend;'
    echo 'define tile'; for j in 0 1 2 3 4 5 6 7 8 9; do echo "  call row translate 0 0 $j;"; done; echo 'defend;'
    echo 'define field'
    for j in 0 1 2 3 4 5 6 7 8 9; do for i in 0 1 2 3 4 5 6 7 8 9; do echo "  call tile translate $((i * 10)) 0 $((j * 10));"; done; done
    echo 'defend;'
    echo 'define scene'
    echo '  call floor translate 0 -0.5 0;'
    for j in 0 1; do for i in 0 1 2 3 4; do echo "  call field translate $((i * 100 - 250)) 0 $((j * 100 - 100));"; done; done
    echo 'defend;'
  } > "$dir/scene.obj"
  view "$dir/user.txt" giga "0 60 160" "0 0 -20" "-140 240 160" "180 160 40"
}
giga
echo "benchmark scenes in $out: 1k 10k 100k 1m giga"
