#!/usr/bin/env bash
# Fresh Debian 12 machine -> the mesher's dependencies installed (not the test
# judges), ssmesh alone built (Release), the main job run on a built-in
# geometry: a mesh file and its summary. scripts/run_tests.sh installs and
# builds everything else.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh --minimal
start=$(date +%s)
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$(nproc)" --target ssmesh
echo "-- built ssmesh in $(( $(date +%s) - start )) s"
out="${1:-box_cylinder.vtu}"
build/release/bin/ssmesh mesh gallery:box_cylinder -o "$out"
echo "-- wrote $out (open it in ParaView)"
