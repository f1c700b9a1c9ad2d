#!/usr/bin/env bash
# README command 1: install, build (Release), render the default scene with both renderers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
scene=scenes/default/scene.obj user=scenes/default/user.txt
build/bin/softgra "$scene" "$user" -o out/default-softgra.png --quiet
echo "wrote out/default-softgra.png (softgra, Gouraud, 3x3 super sampling)"
build/bin/raca "$scene" "$user" -o out/default-raca.png --quiet
echo "wrote out/default-raca.png (raca, shadows, adaptive antialiasing)"
