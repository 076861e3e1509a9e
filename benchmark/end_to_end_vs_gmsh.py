#!/usr/bin/env python3
"""The whole job a user runs, ours against gmsh's, on the same wall and in the
same run: 10 prism layers on the viscous walls, tetrahedra elsewhere.

usage: end_to_end_vs_gmsh.py PATH/TO/ssmesh [WORK_DIR] [--sphere-size S]

Cases:
  sphere   gallery:sphere_farfield, the sphere at surface size S (0.02 by
           default: about 18k wall triangles; 0.015 gives about 32k)
  spheres  gallery:two_spheres at its own sizes (close walls: 1% of the
           radius apart)
Layers: 10, first height 1e-3, ratio 1.2 (absolute, the same for both).

Ours: `ssmesh mesh`, stage times from its summary (surface; layers =
normals, layers and the exact prism checks; fill = patches, front and
fill; check = the exact check of the whole mesh).
gmsh (python3-gmsh, in a child process): our surface mesh (`ssmesh mesh
--stop-after surface`, the same triangles), classifySurfaces,
extrudeBoundaryLayer of the viscous walls along its mesh normals (checks
nothing), a volume between the layers' top and the outer walls, meshed by
HXT (Mesh.Algorithm3D 10). Its layer time is a run with the extrusion
alone; its fill time the rest of a full run. gmsh's mesh is then judged by
`ssmesh check` (exact: positive cells, conforming faces, closed boundary,
no overlap).

Ratios are ours / gmsh over the stages both run (layers, fill; ours
also checks), the surface left out (gmsh starts from our surface).
"""
import math
import os
import re
import subprocess
import sys
import tempfile
import time

LAYERS, FIRST, RATIO = 10, 1e-3, 1.2


def stl_solids(path):
    """Per solid name: its bounding box (min, max)."""
    boxes, name = {}, None
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "solid":
                name = words[1] if len(words) > 1 else ""
                boxes[name] = [[math.inf] * 3, [-math.inf] * 3]
            elif words[0] == "vertex":
                p = [float(w) for w in words[1:4]]
                lo, hi = boxes[name]
                for k in range(3):
                    lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
    return boxes


def gmsh_job(stl, viscous, full):
    """Seconds (classify, generate) and cell counts; with `full` the volume and its tetrahedra too."""
    import gmsh
    solids = stl_solids(stl)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.merge(stl)
    start = time.perf_counter()
    gmsh.model.mesh.classifySurfaces(math.pi, True, False)
    classified = time.perf_counter()

    def distance(tag, box):
        b = gmsh.model.getBoundingBox(2, tag)
        return sum(abs(b[k] - box[0][k]) + abs(b[3 + k] - box[1][k]) for k in range(3))

    walls, others = [], []
    for dim, tag in gmsh.model.getEntities(2):
        closest = min(solids, key=lambda name: distance(tag, solids[name]))
        (walls if closest in viscous else others).append((dim, tag))
    gmsh.option.setNumber("Geometry.ExtrudeReturnLateralEntities", 0)
    heights = [FIRST * (RATIO ** k - 1) / (RATIO - 1) for k in range(1, LAYERS + 1)]
    # our faces point out of the fluid: extrude against them
    out = gmsh.model.geo.extrudeBoundaryLayer(walls, [1] * LAYERS, [-h for h in heights], True)
    if full:
        tops = [tag for dim, tag in out if dim == 2]
        loop = gmsh.model.geo.addSurfaceLoop([tag for _, tag in others] + tops)
        gmsh.model.geo.addVolume([loop])
    gmsh.model.geo.synchronize()
    if full:
        # what is written: the cells and the domain's boundary (walls and outer faces), not the layers' top
        gmsh.model.addPhysicalGroup(3, [tag for _, tag in gmsh.model.getEntities(3)])
        gmsh.model.addPhysicalGroup(2, [tag for _, tag in walls])
        gmsh.model.addPhysicalGroup(2, [tag for _, tag in others])
    gmsh.option.setNumber("Mesh.Algorithm3D", 10)
    before = time.perf_counter()
    gmsh.model.mesh.generate(3)
    done = time.perf_counter()
    counts = {}
    for element_type, tags in zip(*gmsh.model.mesh.getElements(3)[:2]):
        counts[gmsh.model.mesh.getElementProperties(element_type)[0].split()[0].lower()] = len(tags)
    if full:
        gmsh.write(os.path.join(os.path.dirname(stl), "gmsh.msh"))
    gmsh.finalize()
    return classified - start, done - before + (before - classified), counts


def run_gmsh(stl, viscous, full):
    code = ("import sys; sys.path.insert(0, %r); from end_to_end_vs_gmsh import gmsh_job; "
            "r = gmsh_job(%r, %r, %r); print(r[0], r[1], *['%%s=%%d' %% kv for kv in r[2].items()])"
            % (os.path.dirname(os.path.abspath(__file__)), stl, viscous, full))
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if run.returncode != 0:
        lines = [line.strip() for line in (run.stderr + run.stdout).splitlines() if "rror" in line]
        return None, "; ".join(lines[-2:])[:160] if lines else "exit code %d" % run.returncode
    words = run.stdout.split()
    return (float(words[0]), float(words[1]), dict((w.split("=")[0], int(w.split("=")[1])) for w in words[2:])), None


def ours(ssmesh, spec, options, folder):
    start = time.perf_counter()
    text = subprocess.run([ssmesh, "mesh", spec, "-o", os.path.join(folder, "ours.msh")] + options, check=True,
                          capture_output=True, text=True).stdout
    wall = time.perf_counter() - start
    times = dict((k.strip(), float(v)) for k, v in re.findall(r"([a-z ]+) ([0-9.]+)",
                                                                  re.search(r"\n  time \(s\) +(.*)", text).group(1)))
    cells = re.search(r"\n  cells +(\d+) prisms, (\d+) pyramids, (\d+) tetrahedra", text)
    coverage = re.search(r"\n  coverage +([0-9.]+%)", text).group(1)
    valid = "\n  check            valid (exact)" in text
    return times, wall, [int(c) for c in cells.groups()], coverage, valid


def judge(ssmesh, mesh):
    """`ssmesh check` of a mesh file: (verdict, seconds)."""
    start = time.perf_counter()
    r = subprocess.run([ssmesh, "check", mesh], capture_output=True, text=True)
    seconds = time.perf_counter() - start
    text = r.stdout + r.stderr
    if r.returncode == 0:
        return "valid", seconds
    found = re.search(r"(\d+) defects?", text)
    return (found.group(0) if found else text.strip().splitlines()[-1][:80]), seconds


def main():
    args = [a for a in sys.argv[1:]]
    size = 0.02
    if "--sphere-size" in args:
        i = args.index("--sphere-size")
        size = float(args[i + 1])
        del args[i:i + 2]
    if not args:
        print(__doc__)
        return 2
    ssmesh = os.path.abspath(args[0])
    work = args[1] if len(args) > 1 else tempfile.mkdtemp(prefix="end_to_end_")
    layers = ["--layers", str(LAYERS), "--first-height", str(FIRST), "--growth", str(RATIO)]
    cases = [("sphere", "gallery:sphere_farfield", ["--patch-size", "sphere=%g" % size], ["sphere"]),
             ("spheres", "gallery:two_spheres", [], ["sphere1", "sphere2"])]
    for name, spec, sizes, viscous in cases:
        folder = os.path.join(work, name)
        os.makedirs(folder, exist_ok=True)
        times, wall, cells, coverage, valid = ours(ssmesh, spec, sizes + layers, folder)
        stl = os.path.join(folder, "surface.stl")
        subprocess.run([ssmesh, "mesh", spec, "--stop-after", "surface", "-o", stl] + sizes, check=True,
                       capture_output=True)
        walls = sum(1 for line in open(stl) if line.lstrip().startswith("facet"))
        extrusion, failure = run_gmsh(stl, viscous, False)
        whole, failure_whole = run_gmsh(stl, viscous, True) if extrusion else (None, None)
        if whole is None:
            print("\n%s: %s %s (%d surface triangles): ours %.2f s (layers %.2f, fill %.2f, check %.2f), %s prisms, "
                  "%s tetrahedra, coverage %s, %s; gmsh failed: %s" %
                  (name, spec, " ".join(sizes), walls, wall, times.get("layers", 0) + times.get("prism checks", 0),
                   times.get("patches", 0) + times.get("front", 0) + times.get("fill", 0), times.get("check", 0),
                   cells[0], cells[2], coverage, "valid" if valid else "INVALID", failure or failure_whole))
            continue
        g_classify, g_layers, g_layer_cells = extrusion
        g_classify_full, g_all, g_cells = whole
        g_verdict, g_check = judge(ssmesh, os.path.join(folder, "gmsh.msh"))
        o_layers = times.get("layers", 0) + times.get("prism checks", 0)
        o_fill = times.get("patches", 0) + times.get("front", 0) + times.get("fill", 0)
        o_check = times.get("check", 0)
        g_fill = max(g_all - g_layers, 0.0)
        print("\n%s: %s %s (%d surface triangles), %d layers from %g at %g" %
              (name, spec, " ".join(sizes), walls, LAYERS, FIRST, RATIO))
        print("  %-28s %12s %12s %10s" % ("stage (s)", "ours", "gmsh", "ours/gmsh"))
        print("  %-28s %12.2f %12s %10s" % ("surface (ours, shared)", times.get("surface", 0), "-", "-"))
        print("  %-28s %12.2f %12.2f %10.2f" % ("layers (ours: + exact checks)", o_layers, g_layers,
                                              o_layers / g_layers if g_layers else math.inf))
        print("  %-28s %12.2f %12.2f %10.2f" % ("fill", o_fill, g_fill, o_fill / g_fill if g_fill else math.inf))
        print("  %-28s %12.2f %12s %10s" % ("check (exact, whole mesh)", o_check, "none", "-"))
        o_total, g_total = o_layers + o_fill + o_check, g_layers + g_fill
        print("  %-28s %12.2f %12.2f %10.2f" % ("layers to check", o_total, g_total, o_total / g_total))
        print("  %-28s %12.2f %12s" % ("ssmesh mesh, wall clock", wall, "-"))
        print("  %-28s %12s %12s" % ("prisms", cells[0], g_cells.get("prism", 0)))
        print("  %-28s %12s %12s" % ("pyramids", cells[1], g_cells.get("pyramid", 0)))
        print("  %-28s %12s %12s" % ("tetrahedra", cells[2], g_cells.get("tetrahedron", 0)))
        print("  %-28s %12s %12s" % ("layer coverage", coverage, "100% (unchecked)"))
        print("  %-28s %12s %12s" % ("ssmesh check", "valid" if valid else "INVALID", g_verdict))
        print("  (ssmesh check of gmsh's mesh: %.2f s; gmsh's classify %.2f s; its extrusion alone made %d prisms)"
              % (g_check, g_classify, g_layer_cells.get("prism", 0)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
