#!/usr/bin/env python3
"""The cells a segment crosses in a mesh written by ssmesh (.vtu): how many
cells, of which type, lie across a gap between two walls.

usage: cells_across_gap.py MESH.vtu X0,Y0,Z0 X1,Y1,Z1 [SAMPLES]
       cells_across_gap.py MESH.vtu --between PATCH_A PATCH_B [SAMPLES]

The segment is sampled at SAMPLES points (2000 by default, the ends left out);
each sample is located in the cell that holds it (a tetrahedron by its
barycentric coordinates, a prism or a pyramid through the tetrahedra of one
of its splits, which the cell holds whatever the split), and the distinct cells
are counted, by type, in the order met. Take the ends on the two walls (the
closest points of the gap), or give two patches: the segment is then the
shortest between their boundary vertices (a vertex of a wall's mesh, on its
reference surface). A sample in no cell (outside the mesh, or inside a body)
is counted apart.
"""
import sys

import meshio
import numpy as np

SPLITS = {
    "tetra": [(0, 1, 2, 3)],
    "pyramid": [(0, 1, 2, 4), (0, 2, 3, 4)],
    "wedge": [(0, 1, 2, 3), (1, 2, 3, 4), (2, 3, 4, 5)],
}


def patch_vertices(mesh, name):
    if name not in mesh.field_data:
        sys.exit(f"no patch {name} in the mesh (its patches: {', '.join(mesh.field_data)})")
    tag = mesh.field_data[name][0]
    ids = []
    for block, patch in zip(mesh.cells, mesh.cell_data["patch"]):
        if block.type in ("triangle", "quad"):
            ids.append(block.data[np.asarray(patch) == tag].ravel())
    return mesh.points[np.unique(np.concatenate(ids))]


def closest_vertices(mesh, first, second):
    p, q = patch_vertices(mesh, first), patch_vertices(mesh, second)
    best = (np.inf, None, None)
    for start in range(0, len(p), 2000):
        chunk = p[start:start + 2000]
        d = np.linalg.norm(chunk[:, None, :] - q[None, :, :], axis=2)
        i, j = np.unravel_index(np.argmin(d), d.shape)
        if d[i, j] < best[0]:
            best = (d[i, j], chunk[i], q[j])
    return best[1], best[2]


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    mesh = meshio.read(sys.argv[1])
    if sys.argv[2] == "--between":
        a, b = closest_vertices(mesh, sys.argv[3], sys.argv[4])
        print(f"closest vertices of {sys.argv[3]} and {sys.argv[4]}: {a.tolist()} {b.tolist()}")
        sys.argv = sys.argv[:2] + ["", ""] + sys.argv[5:]
    else:
        a = np.array([float(v) for v in sys.argv[2].split(",")])
        b = np.array([float(v) for v in sys.argv[3].split(",")])
    samples = int(sys.argv[4]) if len(sys.argv) > 4 else 2000
    t = (np.arange(samples) + 0.5) / samples
    points = a[None, :] + t[:, None] * (b - a)[None, :]
    lo, hi = points.min(axis=0), points.max(axis=0)
    found = np.full(samples, -1)
    kinds = []
    for block in mesh.cells:
        if block.type not in SPLITS:
            continue
        cells = block.data
        corners = mesh.points[cells]
        keep = np.all(corners.min(axis=1) <= hi, axis=1) & np.all(corners.max(axis=1) >= lo, axis=1)
        for index in np.nonzero(keep)[0]:
            c = corners[index]
            for tet in SPLITS[block.type]:
                p = c[list(tet)]
                m = np.column_stack([p[1] - p[0], p[2] - p[0], p[3] - p[0]])
                try:
                    lam = np.linalg.solve(m, (points - p[0]).T).T
                except np.linalg.LinAlgError:
                    continue
                inside = np.all(lam >= -1e-12, axis=1) & (lam.sum(axis=1) <= 1 + 1e-12) & (found < 0)
                if inside.any():
                    found[inside] = len(kinds)
            if np.any(found == len(kinds)):
                kinds.append(block.type)
    order = []
    for f in found:
        if f >= 0 and (not order or order[-1] != f):
            order.append(f)
    names = {"tetra": "tetrahedra", "wedge": "prisms", "pyramid": "pyramids"}
    counts = {}
    for f in order:
        counts[names[kinds[f]]] = counts.get(names[kinds[f]], 0) + 1
    length = np.linalg.norm(b - a)
    print(f"segment of length {length:.6g}: {len(order)} cells across ("
          + ", ".join(f"{n} {k}" for k, n in counts.items()) + ")"
          + (f", {np.sum(found < 0)} of {samples} samples in no cell" if np.any(found < 0) else ""))
    sequence = "".join({"tetra": "T", "wedge": "P", "pyramid": "Y"}[kinds[f]] for f in order)
    print("in order (P prism, Y pyramid, T tetrahedron): " + sequence)


if __name__ == "__main__":
    main()
