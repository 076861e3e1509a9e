#!/usr/bin/env bash
# Installs the Debian 12 packages the package, its tests and its peers need,
# only those that are missing. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev libeigen3-dev libtbb-dev zlib1g-dev
  libgtest-dev libbenchmark-dev doxygen
  # outside judges and peers used by the tests
  gmsh python3-gmsh python3-meshio python3-numpy openfoam tetgen
  # CGNS output, its checker (cgnscheck) and an independent reader of its HDF5 tree (h5py)
  libcgns-dev cgns-convert python3-h5py
  # CAD input (STEP, IGES, BREP) through OpenCASCADE
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-ocaf-dev
)
if [ "${1:-}" = "--minimal" ]; then
  packages=(build-essential cmake ccache pkg-config libcgal-dev libboost-dev libgmp-dev libmpfr-dev libeigen3-dev libtbb-dev
            zlib1g-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "-- all ${#packages[@]} Debian packages are installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "-- installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
