#!/usr/bin/env python3
"""Times our quasinormals and prism-layer inflation (10 layers) against gmsh's
boundary-layer extrusion (extrudeBoundaryLayer, which checks nothing) on the
same sphere walls of about 10k, 100k and 1M triangles, in the same run.

usage: layers_vs_gmsh.py PATH/TO/layers_vs_gmsh [SIZES...]   (default 10000 100000 1000000)

Ours: "normals" = compute_quasinormals(); "layers" = inflate_layers() with
the automatic thickness field, which builds every prism and checks it
exactly (15 orientation predicates); "unchecked" = inflate_layers() without
it (placement only, like gmsh). gmsh: merge the STL, classify, extrude 10
layers along its mesh normals, generate(3) (the extruded prisms only).
"""
import math
import os
import subprocess
import sys
import tempfile
import time


def gmsh_extrusion(stl, layers=10, first=1e-4, ratio=1.2):
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.merge(stl)
    start = time.perf_counter()
    gmsh.model.mesh.classifySurfaces(math.pi, True, False)
    gmsh.option.setNumber("Geometry.ExtrudeReturnLateralEntities", 0)
    heights = [first * (ratio ** k - 1) / (ratio - 1) for k in range(1, layers + 1)]
    # our faces point into the sphere (out of the fluid): extrude against them
    gmsh.model.geo.extrudeBoundaryLayer(gmsh.model.getEntities(2), [1] * layers, [-h for h in heights], True)
    gmsh.model.geo.synchronize()
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - start
    types, tags, _ = gmsh.model.mesh.getElements(3)
    prisms = sum(len(t) for ty, t in zip(types, tags) if ty == 6)
    gmsh.finalize()
    return seconds, prisms


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    driver = sys.argv[1]
    sizes = [int(s) for s in sys.argv[2:]] or [10000, 100000, 1000000]
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for n in sizes:
            stl = os.path.join(folder, "sphere_%d.stl" % n)
            out = subprocess.run([driver, str(n), stl], check=True, capture_output=True, text=True).stdout
            ours = dict(item.split("=") for item in out.split())
            # gmsh in a child process, so that its memory and threads do not mix with the next size
            code = ("import sys; sys.path.insert(0, %r); from layers_vs_gmsh import gmsh_extrusion; "
                    "print(*gmsh_extrusion(%r))" % (os.path.dirname(os.path.abspath(__file__)), stl))
            g = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout.split()
            rows.append((ours, float(g[0]), int(g[1])))
    print("%10s %10s %9s %9s %11s %9s %10s %12s %12s" % ("triangles", "prisms", "normals", "layers", "unchecked",
                                                     "gmsh", "gmsh_pri", "ours/gmsh", "unchk/gmsh"))
    for ours, gmsh_s, gmsh_prisms in rows:
        normals, layers, unchecked = float(ours["normals_s"]), float(ours["layers_s"]), float(ours["layers_unchecked_s"])
        print("%10s %10s %9.3f %9.3f %11.3f %9.3f %10d %12.2f %12.2f" % (
            ours["triangles"], ours["prisms"], normals, layers, unchecked, gmsh_s, gmsh_prisms,
            (normals + layers) / gmsh_s, (normals + unchecked) / gmsh_s))
    # where the normals' time goes, per phase of compute_quasinormals() (seconds, and per triangle)
    phases = [k for k in rows[0][0] if k.startswith("normals_") and k != "normals_s"]
    if phases:
        print("\nnormals by phase (s; us per triangle in brackets)")
        print("%10s " % "triangles" + " ".join("%22s" % p[len("normals_"):-2] for p in phases))
        for ours, _, _ in rows:
            n = int(ours["triangles"])
            print("%10d " % n + " ".join("%12.3f [%7.3f]" % (float(ours[p]), 1e6 * float(ours[p]) / n)
                                         for p in phases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
