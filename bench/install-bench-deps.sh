#!/usr/bin/env bash
# Installs the Debian 12 packages bench/run.sh needs on top of scripts/install-deps.sh's:
# the peers (POV-Ray 3.7, Embree 3, Mesa's OSMesa), Google Benchmark, GNU time for peak
# memory, OpenImageIO's idiff. Run as root or with sudo; a no-op when all are present.
set -euo pipefail
packages=(povray libembree-dev libosmesa6-dev libbenchmark-dev time openimageio-tools pkg-config)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
