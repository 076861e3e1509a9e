#!/usr/bin/env python3
# Copyright (c) 2026 The Semistructured_mesh_3 authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compares fill_with_tetrahedra() with TetGen (-pYq1.4: boundary kept, radius-edge
ratio 1.4) and Gmsh's HXT and Delaunay 3D (one thread), on the same fronts in the
same run. Prints a markdown table (tetrahedra, processor seconds, tetrahedra per
second, worst and mean dihedral angle, share of angles under 20 degrees) and the ratios.

usage: fill_vs_peers.py --driver PATH/TO/fill_vs_peers [--cases sphere-4 ...] [--repeats N]

The driver (benchmark/fill_vs_peers.cpp, built with -DSSM3_BUILD_BENCHMARKS=ON)
writes each front as .smesh (TetGen) and .stl (Gmsh, one solid per shell) and
fills it itself. Times are processor times (so other work on a shared machine does
not count) of the volume meshing alone: TetGen's total minus its output time (TetGen
times itself with clock()), Gmsh's generate(3) (time.process_time, one thread), our
fill_with_tetrahedra() call (std::clock in the driver). Needs tetgen on
the PATH and the gmsh and numpy Python modules.
"""
import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

EDGES = [(0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2), (1, 2, 0, 3), (1, 3, 0, 2), (2, 3, 0, 1)]


def dihedral_statistics(points, tetrahedra):
    """Worst and mean dihedral angle (degrees) and the share of angles under 20 degrees."""
    p = points[tetrahedra]
    angles = []
    for i, j, k, l in EDGES:
        axis = p[:, j] - p[:, i]
        n1 = np.cross(axis, p[:, k] - p[:, i])
        n2 = np.cross(axis, p[:, l] - p[:, i])
        c = np.einsum("ij,ij->i", n1, n2) / (np.linalg.norm(n1, axis=1) * np.linalg.norm(n2, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))
    a = np.concatenate(angles)
    return float(a.min()), float(a.mean()), float((a < 20.0).mean())


def run_tetgen(stem, repeats):
    best = None
    for _ in range(repeats):
        out = subprocess.run(["tetgen", "-pYq1.4", stem + ".smesh"], capture_output=True, text=True, check=True).stdout
        total = float(re.search(r"Total running seconds:\s*([0-9.eE+-]+)", out).group(1))
        output = float(re.search(r"Output seconds:\s*([0-9.eE+-]+)", out).group(1))
        best = total - output if best is None else min(best, total - output)
    nodes = np.loadtxt(stem + ".1.node", skiprows=1, comments="#", ndmin=2)
    elements = np.loadtxt(stem + ".1.ele", skiprows=1, comments="#", dtype=np.int64, ndmin=2)
    first = int(nodes[0, 0])
    points = nodes[:, 1:4]
    tetrahedra = elements[:, 1:5] - first
    return len(tetrahedra), best, dihedral_statistics(points, tetrahedra)


def run_gmsh(stem, algorithm, front_faces, repeats):
    import gmsh

    best = None
    for _ in range(repeats):
        gmsh.initialize()
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.option.setNumber("Mesh.MaxNumThreads3D", 1)
        gmsh.merge(stem + ".stl")
        loops = [gmsh.model.geo.addSurfaceLoop([tag]) for _, tag in gmsh.model.getEntities(2)]
        gmsh.model.geo.addVolume(loops)
        gmsh.model.geo.synchronize()
        gmsh.option.setNumber("Mesh.Algorithm3D", algorithm)
        start = time.process_time()
        gmsh.model.mesh.generate(3)
        seconds = time.process_time() - start
        node_tags, coordinates, _ = gmsh.model.mesh.getNodes()
        types, _, element_nodes = gmsh.model.mesh.getElements(3)
        triangle_types, _, triangle_nodes = gmsh.model.mesh.getElements(2)
        gmsh.finalize()
        best = seconds if best is None else min(best, seconds)
    index = np.zeros(int(node_tags.max()) + 1, dtype=np.int64)
    index[node_tags.astype(np.int64)] = np.arange(len(node_tags))
    points = coordinates.reshape(-1, 3)
    tets = element_nodes[list(types).index(4)].astype(np.int64).reshape(-1, 4)
    triangles = sum(len(n) // 3 for t, n in zip(triangle_types, triangle_nodes) if t == 2)
    if triangles != front_faces:
        print(f"warning: gmsh changed the boundary ({triangles} triangles, front has {front_faces})", file=sys.stderr)
    return len(tets), best, dihedral_statistics(points, index[tets])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--driver", required=True, help="the fill_vs_peers program")
    parser.add_argument("--cases", nargs="*", default=["sphere-4", "sphere-5", "cube-24", "sphere-in-box", "graded",
                                                         "layered-sphere", "cylinder-channel"])
    parser.add_argument("--repeats", type=int, default=3, help="runs per mesher and case; the fastest counts")
    args = parser.parse_args()
    if shutil.which("tetgen") is None:
        sys.exit("tetgen is not on the PATH")

    rows = []
    with tempfile.TemporaryDirectory() as directory:
        for case in args.cases:
            ours = json.loads(subprocess.run([args.driver, case, directory, str(args.repeats)], capture_output=True,
                                             text=True, check=True).stdout)
            if "error" in ours:
                print(f"{case}: fill_with_tetrahedra failed: {ours['error']}", file=sys.stderr)
                continue
            stem = f"{directory}/{case}"
            results = {"fill_with_tetrahedra": (ours["tetrahedra"], ours["seconds"],
                                                (ours["min_dihedral"], ours["mean_dihedral"], ours["below_20"]))}
            results["tetgen -pYq1.4"] = run_tetgen(stem, args.repeats)
            results["gmsh HXT"] = run_gmsh(stem, 10, ours["front_faces"], args.repeats)
            results["gmsh Delaunay"] = run_gmsh(stem, 1, ours["front_faces"], args.repeats)
            rows.append((case, ours["front_faces"], results))

    print("| case | front faces | mesher | tetrahedra | CPU seconds | tetrahedra/s | min dihedral | mean dihedral | < 20 deg |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case, faces, results in rows:
        for name, (tets, seconds, (worst, mean, below)) in results.items():
            print(f"| {case} | {faces} | {name} | {tets} | {seconds:.3f} | {tets / seconds:.0f} | {worst:.2f} | "
                  f"{mean:.2f} | {100 * below:.2f}% |")
    print()
    print("| case | rate / HXT rate | rate / TetGen rate | min dihedral - TetGen's | min dihedral - HXT's |")
    print("|---|---|---|---|---|")
    for case, faces, results in rows:
        o, t, h = results["fill_with_tetrahedra"], results["tetgen -pYq1.4"], results["gmsh HXT"]
        rate = lambda r: r[0] / r[1]
        print(f"| {case} | {rate(o) / rate(h):.2f} | {rate(o) / rate(t):.2f} | {o[2][0] - t[2][0]:+.2f} | "
              f"{o[2][0] - h[2][0]:+.2f} |")


if __name__ == "__main__":
    main()
