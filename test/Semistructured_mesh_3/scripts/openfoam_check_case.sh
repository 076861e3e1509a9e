#!/usr/bin/env bash
# Outside judge of a polyMesh we wrote ourselves: runs OpenFOAM's checkMesh on
# a case folder (the packaged OpenFOAM finds its etc/ files through
# WM_PROJECT_DIR, which is set to the Debian location unless given).
# Usage: openfoam_check_case.sh CASE_DIR [checkMesh options...]
# Prints checkMesh's output; exits with checkMesh's code.
set -u
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
case_dir="$1"; shift
exec checkMesh -case "$case_dir" "$@"
