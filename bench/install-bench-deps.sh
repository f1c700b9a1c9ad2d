#!/usr/bin/env bash
# Installs the Debian 12 packages bench/run.sh needs on top of scripts/install-deps.sh's:
# the peers (POV-Ray 3.7, Embree 3, Mesa's OSMesa, f3d under Xvfb), Google Benchmark, GNU time for peak
# memory, OpenImageIO's idiff. Run as root or with sudo; a no-op when all are present.
set -euo pipefail
exec "$(dirname "$0")/../scripts/install-deps.sh" povray libembree-dev libosmesa6-dev libbenchmark-dev time \
  openimageio-tools pkg-config f3d xvfb xauth
