#!/usr/bin/env bash
# generate.sh BUILD_DIR OUT_DIR: builds the figure scenes of the paper in OUT_DIR/fig3 ...
# OUT_DIR/fig6 — the hand-written object and user files of scenes/figN copied, and the
# objects they include made by the generators in BUILD_DIR/bin (check, donut, cylinder,
# sphere, lathe). The build runs it into BUILD_DIR/scenes; see scenes/README.md.
set -euo pipefail

if [[ $# -ne 2 ]]; then
    echo "usage: $0 BUILD_DIR OUT_DIR" >&2
    exit 2
fi
bin="$1/bin"
out="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
profiles="$here/profiles"

for tool in check donut cylinder sphere lathe; do
    if [[ ! -x "$bin/$tool" ]]; then
        echo "$0: error: $bin/$tool not found (build the project first)" >&2
        exit 1
    fi
done

# gen FIG FILE TOOL ARGS...: writes OUT_DIR/FIG/FILE from `TOOL ARGS...`, complete or not at all.
gen() {
    local fig="$1" file="$2" tool="$3"
    shift 3
    "$bin/$tool" "$@" > "$out/$fig/$file.tmp"
    mv "$out/$fig/$file.tmp" "$out/$fig/$file"
}

for fig in fig3 fig4 fig5 fig6; do
    mkdir -p "$out/$fig"
    cp "$here/$fig/scene.obj" "$here/$fig/user.txt" "$out/$fig/"
done

# Figure 3: wire frame — a house, a round tower with a dome, a ring, on a grid of ground.
gen fig3 ground.obj check 12 12 0.5 green '#208020' --name ground
gen fig3 tower.obj cylinder 0.45 2.2 16 yellow --name tower
gen fig3 dome.obj sphere 0.45 8 16 orange --name dome
gen fig3 ring.obj donut 0.6 0.15 20 8 cyan --name ring

# Figure 4: a glass still life on a checked tablecloth.
gen fig4 cloth.obj check 20 12 0.25 '#F0F0F0' '#B02020' --name cloth
gen fig4 goblet.obj lathe "$profiles/goblet.txt" 48 '#D8E8F8' --name goblet
gen fig4 tumbler.obj lathe "$profiles/tumbler.txt" 40 '#C8E8E0' --name tumbler
gen fig4 flute.obj lathe "$profiles/flute.txt" 40 '#E8F0FF' --name flute
gen fig4 bottle.obj lathe "$profiles/bottle.txt" 40 '#205030' --name bottle
gen fig4 orange.obj sphere 0.22 12 24 orange --name orange
gen fig4 apple.obj sphere 0.22 12 24 '#C02018' --name apple

# Figure 5: glasses, Phong shaded.
gen fig5 floor.obj check 8 8 1 '#484858' '#303040' --name floor
gen fig5 goblet.obj lathe "$profiles/goblet.txt" 64 '#D0E0F8' --name goblet
gen fig5 flute.obj lathe "$profiles/flute.txt" 64 '#E0ECFF' --name flute
gen fig5 tumbler.obj lathe "$profiles/tumbler.txt" 64 '#C8E4E8' --name tumbler
gen fig5 vase.obj lathe "$profiles/vase.txt" 64 '#A8C8F0' --name vase

# Figure 6: ray casting — every generator on a checkerboard, two lights, shadows.
gen fig6 board.obj check 10 10 0.6 white '#303030' --name board
gen fig6 donut.obj donut 0.55 0.2 48 24 '#E08020' --name donut
gen fig6 column.obj cylinder 0.35 1.6 48 '#4070D0' --name column
gen fig6 ball.obj sphere 0.6 24 48 '#D02020' --name ball
gen fig6 goblet.obj lathe "$profiles/goblet.txt" 64 '#C8E0F0' --name goblet
