#!/usr/bin/env python3
# Where the least dihedral angles of a hybrid mesh are: each gallery case is
# meshed by `ssmesh mesh` to VTU (default options), then the least dihedral
# angle is broken down by the cell's origin (region and type: layer prisms,
# layer pyramids and tetrahedra of collapsed columns, fill tetrahedra), with
# the number of cells under 1, 5 and 10 degrees. For the layer tetrahedra it
# also prints the taper: a collapsed column with two nodes clamped is a stack
# of tetrahedra (a, c, b_k-1, b_k) whose angle at the clamped edge ac is the
# angle the layer step b_k-1 b_k subtends from that edge, at most
# atan(step / distance) and less where the step leans on the plane (a, c, b);
# no split changes it (the cell is a tetrahedron and its faces are shared with
# the neighbouring layer cells). The script prints measured / atan(step /
# distance) for the layer tetrahedra under 5 degrees.
#
# Usage: /usr/bin/python3 dihedral_by_cell_origin.py SSMESH WORK_DIR [CASE ...] [-- SSMESH_OPTIONS ...]
# Needs numpy and meshio (Debian's python3-numpy, python3-meshio).
import os
import re
import subprocess
import sys

import meshio
import numpy as np

DEFAULT_CASES = ["leaned_cylinder", "annular_cascade", "turbine_vane", "half_nacelle"]
REGIONS = {0: "layer", 1: "transition", 2: "fill"}
# local faces of the VTK cell types (any orientation: normals are turned outward below)
FACES = {
    "tetra": [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)],
    "pyramid": [(0, 1, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
}


def area_vector(q):
    n = np.zeros(3)
    for i in range(len(q)):
        n += np.cross(q[i], q[(i + 1) % len(q)])
    return 0.5 * n


def least_angle(x, faces):
    """The least dihedral angle of a cell (degrees) and the edge where it is."""
    centre = x.mean(axis=0)
    normals = []
    for f in faces:
        n = area_vector(x[list(f)])
        if np.dot(n, x[list(f)].mean(axis=0) - centre) < 0:
            n = -n
        normals.append(n)
    edges = {}
    for i, f in enumerate(faces):
        for k in range(len(f)):
            edges.setdefault(tuple(sorted((f[k], f[(k + 1) % len(f)]))), []).append(i)
    best, where = 180.0, None
    for e, (f, g) in edges.items():
        a = 180 - np.degrees(np.arctan2(np.linalg.norm(np.cross(normals[f], normals[g])), np.dot(normals[f], normals[g])))
        if a < best:
            best, where = a, e
    return best, where


def taper(x, edge):
    """atan(length of the opposite edge / its distance from `edge`), degrees: the wedge bound."""
    i, j = edge
    k, l = [m for m in range(4) if m not in edge]
    axis = (x[j] - x[i]) / np.linalg.norm(x[j] - x[i])
    mid = 0.5 * (x[k] + x[l]) - x[i]
    distance = np.linalg.norm(mid - np.dot(mid, axis) * axis)
    return np.degrees(np.arctan2(np.linalg.norm(x[l] - x[k]), distance))


def analyse(path):
    m = meshio.read(path)
    rows = {}
    tapers = []
    for b, block in enumerate(m.cells):
        if block.type not in FACES:
            continue
        regions = m.cell_data["region"][b]
        for cell, region in zip(block.data, regions):
            x = m.points[cell]
            angle, edge = least_angle(x, FACES[block.type])
            key = (REGIONS.get(int(region), str(region)), block.type)
            r = rows.setdefault(key, {"cells": 0, "least": 180.0, "under": [0, 0, 0]})
            r["cells"] += 1
            r["least"] = min(r["least"], angle)
            for n, bound in enumerate((1, 5, 10)):
                r["under"][n] += angle < bound
            if key == ("layer", "tetra") and angle < 5:
                tapers.append(angle / taper(x, edge))
    return rows, tapers


def main():
    args = sys.argv[1:]
    options = []
    if "--" in args:
        options = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    if len(args) < 2:
        sys.exit(__doc__ or "usage: dihedral_by_cell_origin.py SSMESH WORK_DIR [CASE ...] [-- OPTIONS]")
    ssmesh, work = args[0], args[1]
    cases = args[2:] or DEFAULT_CASES
    os.makedirs(work, exist_ok=True)
    for case in cases:
        out = os.path.join(work, case + ".vtu")
        p = subprocess.run([ssmesh, "mesh", "gallery:" + case, "-o", out] + options,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if p.returncode != 0:
            print("%s: ssmesh exit %d" % (case, p.returncode))
            continue
        fill = re.search(r"^\[fill\] done in ([\d.]+) s", p.stdout, re.MULTILINE)
        rows, tapers = analyse(out)
        print("%s (fill %s s)" % (case, fill.group(1) if fill else "-"))
        print("  %-10s %-8s %8s %10s %6s %6s %6s" % ("origin", "type", "cells", "least", "<1", "<5", "<10"))
        for (origin, kind), r in sorted(rows.items()):
            print("  %-10s %-8s %8d %10.3f %6d %6d %6d" % (origin, kind, r["cells"], r["least"], *r["under"]))
        if tapers:
            print("  layer tetrahedra under 5 degrees: measured / atan(step / distance) in [%.2f, %.2f]" %
                  (min(tapers), max(tapers)))


if __name__ == "__main__":
    main()
