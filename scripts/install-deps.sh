#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need, plus any package names given
# as arguments (run as root; a no-op when present).
set -euo pipefail
packages=(g++ cmake make pkg-config libglm-dev libopenimageio-dev openimageio-tools libcli11-dev zlib1g-dev parallel
          libgtest-dev googletest libassimp-dev assimp-testmodels "$@")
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
