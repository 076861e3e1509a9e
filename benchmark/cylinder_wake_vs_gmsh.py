#!/usr/bin/env python3
"""gallery:cylinder_wake meshed by ssmesh and by gmsh on the same sizing, in
the same run: cell counts, cell sizes in the wake and near the cylinder, the
least dihedral angle of the tetrahedra, time.

usage: cylinder_wake_vs_gmsh.py PATH/TO/ssmesh [WORK_DIR]

The sizing is the case's own (see the user manual, "Sizing"): far field 0.4,
0.04 on the cylinder graded at 1.1 from it (0.04 + 0.1 d, capped at 0.4), the
wake of the cylinder (|y| < 0.5, from x = -0.5 to x = 5) at 0.06 growing at
1.2 outside. gmsh (OpenCASCADE box minus cylinder, a Distance field from the
cylinder and a MathEval field for the wake, their Min as the background
field, Delaunay 3D) makes tetrahedra only: gmsh's boundary layers do not
extrude on an OpenCASCADE volume, so its count is compared with ours without
our 10 layers of prisms as well as with them.
"""
import math
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np


def sizes(points, tets):
    """Mean edge length and least dihedral angle (degrees) of each tetrahedron."""
    p = points[tets]
    edges = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    mean_edge = np.mean([np.linalg.norm(p[:, a] - p[:, b], axis=1) for a, b in edges], axis=0)
    least = np.full(len(tets), 180.0)
    for a, b in edges:
        c, d = [k for k in range(4) if k not in (a, b)]
        axis = p[:, b] - p[:, a]
        n1 = np.cross(axis, p[:, c] - p[:, a])
        n2 = np.cross(axis, p[:, d] - p[:, a])
        cos = np.sum(n1 * n2, axis=1) / (np.linalg.norm(n1, axis=1) * np.linalg.norm(n2, axis=1))
        least = np.minimum(least, np.degrees(np.arccos(np.clip(cos, -1, 1))))
    centre = p.mean(axis=1)
    return mean_edge, least, centre


def report(name, points, tets, other_cells, seconds):
    mean_edge, least, centre = sizes(points, tets)
    wake = (centre[:, 0] > 0.5) & (centre[:, 0] < 5) & (np.abs(centre[:, 1]) < 0.5)
    near = np.hypot(centre[:, 0], centre[:, 1]) < 0.7
    far = (np.abs(centre[:, 0]) > 8) | (np.abs(centre[:, 1]) > 8)
    print(f"{name}: {len(tets) + other_cells} cells ({len(tets)} tetrahedra, {other_cells} prisms), {seconds:.1f} s")
    print(f"  tetrahedra least dihedral {least.min():.1f} deg")
    for what, sel in (("wake 0.5<x<5 |y|<0.5", wake), ("r < 0.7", near), ("far |x|>8 or |y|>8", far)):
        if sel.any():
            e = mean_edge[sel]
            print(f"  {what}: {sel.sum()} tets, mean edge {e.mean():.4f} (median {np.median(e):.4f}, "
                  f"95% below {np.percentile(e, 95):.4f})")


def ours(ssmesh, work):
    out = os.path.join(work, "cylinder_wake.vtu")
    start = time.perf_counter()
    run = subprocess.run([ssmesh, "mesh", "gallery:cylinder_wake", "-o", out], capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        print(run.stdout, run.stderr)
        sys.exit(1)
    import meshio
    m = meshio.read(out)
    tets = np.concatenate([b.data for b in m.cells if b.type == "tetra"])
    prisms = sum(len(b.data) for b in m.cells if b.type == "wedge")
    report("ssmesh (10 layers + tetrahedra)", m.points, tets, prisms, seconds)
    for line in run.stdout.splitlines():
        if re.match(r"\s+(surface|transition|check)\s", line):
            print("  " + line.strip())


def gmsh_mesh():
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("cylinder_wake")
    box = gmsh.model.occ.addBox(-10, -10, 0, 30, 20, 0.2)
    cylinder = gmsh.model.occ.addCylinder(0, 0, -0.1, 0, 0, 0.4, 0.5)
    gmsh.model.occ.cut([(3, box)], [(3, cylinder)])
    gmsh.model.occ.synchronize()
    walls = [s[1] for s in gmsh.model.getEntities(2)
             if abs(gmsh.model.occ.getCenterOfMass(2, s[1])[0]) < 1e-6 and
             abs(gmsh.model.occ.getCenterOfMass(2, s[1])[1]) < 1e-6 and gmsh.model.occ.getMass(2, s[1]) < 1]
    f = gmsh.model.mesh.field
    distance = f.add("Distance")
    f.setNumbers(distance, "FacesList", walls)
    f.setNumber(distance, "NumPointsPerCurve", 200)
    graded = f.add("MathEval")
    f.setString(graded, "F", f"Min(0.4, 0.04 + 0.1 * F{distance})")
    wake = f.add("MathEval")
    # distance to the swept shadow x in [-0.5, 5], |y| <= 0.5 (the slab is inside it in z)
    dx = "Max(Max(-0.5 - x, x - 5), 0)"
    dy = "Max(Abs(y) - 0.5, 0)"
    f.setString(wake, "F", f"0.06 + 0.2 * Sqrt({dx} * {dx} + {dy} * {dy})")
    both = f.add("Min")
    f.setNumbers(both, "FieldsList", [graded, wake])
    f.setAsBackgroundMesh(both)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm3D", 1)
    start = time.perf_counter()
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - start
    nodes, coords, _ = gmsh.model.mesh.getNodes()
    points = np.zeros((int(nodes.max()) + 1, 3))
    points[nodes.astype(int)] = coords.reshape(-1, 3)
    types, _, node_tags = gmsh.model.mesh.getElements(3)
    tets = np.concatenate([n.reshape(-1, 4) for t, n in zip(types, node_tags) if t == 4]).astype(int)
    triangles = sum(len(n) // 3 for t, n in zip(*gmsh.model.mesh.getElements(2)[::2]) if t == 2)
    gmsh.finalize()
    report("gmsh (tetrahedra only, same field)", points, tets, 0, seconds)
    print(f"  surface {triangles} triangles")


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        sys.exit(2)
    work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    ours(sys.argv[1], work)
    gmsh_mesh()


if __name__ == "__main__":
    main()
