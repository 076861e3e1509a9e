#!/usr/bin/env bash
# Fresh Debian 12 machine -> dependencies installed, ssmesh built (Release),
# the main job run on a built-in geometry: a mesh file and its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh Release
out="${1:-box_cylinder.vtu}"
build/release/bin/ssmesh mesh gallery:box_cylinder -o "$out"
echo "-- wrote $out (open it in ParaView)"
