#!/usr/bin/env bash
# render-figures.sh BUILD_DIR OUT_DIR [RENDERER OPTIONS...]: generates the figure scenes
# (scenes/generate.sh) into OUT_DIR/scenes and renders the paper's figures 3-6 into
# OUT_DIR/fig3.png ... fig6.png with the programs in BUILD_DIR/bin. Extra options go to every
# renderer, e.g. `--size 480 360`. Figure 6 needs raca: where raca is missing or fails it is
# skipped with a message, and the script still succeeds. See scenes/README.md.
set -euo pipefail

if [[ $# -lt 2 ]]; then
    echo "usage: $0 BUILD_DIR OUT_DIR [RENDERER OPTIONS...]" >&2
    exit 2
fi
build="$1"
out="$2"
shift 2
bin="$build/bin"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
scenes="$out/scenes"

mkdir -p "$out"
"$here/generate.sh" "$build" "$scenes"

# render FIG PROGRAM OPTIONS...: OUT_DIR/FIG.png from OUT_DIR/scenes/FIG.
render() {
    local fig="$1" program="$2"
    shift 2
    echo "$fig: $program $*"
    "$bin/$program" "$scenes/$fig/scene.obj" "$scenes/$fig/user.txt" -o "$out/$fig.png" --quiet "$@"
}

render fig3 softgra --wireframe "$@"
render fig4 softgra --shading gouraud "$@"
render fig5 softgra --shading phong "$@"

# Figure 6 is the ray caster's: shadows of two lights, adaptive antialiasing.
if [[ -x "$bin/raca" ]]; then
    rm -f "$out/fig6.png"
    if render fig6 raca --aa adaptive --normals interpolated "$@" && [[ -s "$out/fig6.png" ]]; then
        :
    else
        echo "fig6: raca failed or wrote no image; skipped" >&2
    fi
else
    echo "fig6: $bin/raca not found; skipped" >&2
fi
