#!/usr/bin/env bash
# Configures and builds the package in build/<type> (default: Release).
# Usage: scripts/build.sh [Release|Debug|Sanitize] [extra cmake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
type="${1:-Release}"; shift || true
dir="build/$(echo "$type" | tr '[:upper:]' '[:lower:]')"
args=(-DCMAKE_BUILD_TYPE="$type")
if [ "$type" = "Sanitize" ]; then
  # only the focused test subset: no tools, no examples
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSSM3_SANITIZE=ON -DSSM3_BUILD_TOOLS=OFF -DSSM3_BUILD_EXAMPLES=OFF)
fi
cmake -S . -B "$dir" "${args[@]}" "$@"
cmake --build "$dir" -j "$(nproc)"
echo "-- built in $dir"
