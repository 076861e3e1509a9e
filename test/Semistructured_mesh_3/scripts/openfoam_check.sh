#!/usr/bin/env bash
# Outside judge: converts a Gmsh .msh 2.2 file with OpenFOAM's gmshToFoam and
# runs checkMesh on it (default checks, then -allGeometry -allTopology).
# Usage: openfoam_check.sh MESH.msh CASE_DIR
# Prints the tools' output; exit 0 when both ran (the verdict is in the text).
set -u
msh="$1"; case_dir="$2"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
rm -rf "$case_dir"; mkdir -p "$case_dir/system" "$case_dir/constant"
header() { printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object %s;\n}\n' "$1"; }
{ header controlDict
  printf 'application none;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n'; } > "$case_dir/system/controlDict"
{ header fvSchemes
  printf 'ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\ndivSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n'; } > "$case_dir/system/fvSchemes"
{ header fvSolution; printf 'solvers {}\n'; } > "$case_dir/system/fvSolution"
echo "#### gmshToFoam"
gmshToFoam -case "$case_dir" "$msh" || { echo "gmshToFoam failed with code $?"; exit 3; }
echo "#### checkMesh"
checkMesh -case "$case_dir" || echo "checkMesh exit code $?"
echo "#### checkMesh -allGeometry -allTopology"
checkMesh -case "$case_dir" -allGeometry -allTopology || echo "checkMesh exit code $?"
exit 0
