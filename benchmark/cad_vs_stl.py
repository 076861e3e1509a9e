#!/usr/bin/env python3
# The gallery cases that have a CAD form, meshed end to end from their STEP
# file and from their STL (`ssmesh gallery CASE -o FILE`), with the same
# options (the case's viscous patches and sizes): validity by our exact check
# and by OpenFOAM's checkMesh, coverage, least dihedral angle, and how far the
# wall's nodes lie from the exact cylinder, read from the STEP file itself
# (CYLINDRICAL_SURFACE and its placement). One table row per input.
#
# Usage: cad_vs_stl.py SSMESH WORK_DIR [CASE ...]
# checkMesh must be on PATH (Debian's openfoam package).
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gallery_end_to_end import field, run_case  # noqa: E402

CASES = ["box_cylinder", "leaned_cylinder", "cylinder_slab", "cylinder_near_floor", "cylinder_wake",
         "leaned_cylinder?merged=1&angle=60"]


def cylinder_of_step(path):
    """Axis point, axis direction and radius of the one CYLINDRICAL_SURFACE of a STEP file."""
    text = open(path).read()
    entities = dict(re.findall(r"#(\d+)\s*=\s*([^;]*);", text.replace("\n", " ")))
    cyl = next(v for v in entities.values() if v.startswith("CYLINDRICAL_SURFACE"))
    place, radius = re.match(r"CYLINDRICAL_SURFACE\('[^']*',#(\d+),([^)]*)\)", cyl).groups()
    point, axis = re.match(r"AXIS2_PLACEMENT_3D\('[^']*',#(\d+),#(\d+)", entities[place]).groups()
    numbers = lambda e: [float(x) for x in re.search(r"\(([^()]*)\)\s*\)\s*$", entities[e]).group(1).split(",")]
    return numbers(point), numbers(axis), float(radius)


def distance_off(stl, patch, cylinder):
    """The largest distance of the vertices of solid PATCH of an ASCII STL from the cylinder."""
    (p0, d, r), worst, inside = cylinder, 0.0, False
    n = math.sqrt(sum(x * x for x in d))
    d = [x / n for x in d]
    for line in open(stl):
        words = line.split()
        if words[:1] == ["solid"]:
            inside = len(words) > 1 and words[1] == patch
        elif inside and words[:1] == ["vertex"]:
            q = [float(x) - y for x, y in zip(words[1:4], p0)]
            along = sum(a * b for a, b in zip(q, d))
            off = math.sqrt(max(0.0, sum(x * x for x in q) - along * along))
            worst = max(worst, abs(off - r))
    return worst


def gallery_options(ssmesh, case):
    """The case's viscous patches and sizes as options for a file input."""
    text = subprocess.run([ssmesh, "gallery"], stdout=subprocess.PIPE, text=True).stdout  # every case described
    name = case.split("?")[0]
    block = text[text.find("\n" + name + "\n") + 1:]
    block = block[:block.find("\n\n")]
    options = ["--viscous", field(r"^\s+viscous: (.*)$", block).replace(" ", "")]
    sizing = field(r"^\s+sizing: (.*)$", block, "")
    for part in re.split(r"[,;] ", sizing):
        words = part.split()
        if words[:1] == ["size"]:
            options += ["--size", words[1]]
        elif words[:3] == ["first", "layer", "height"]:
            options += ["--first-height", words[3]]
        elif len(words) == 2:
            options += ["--patch-size", words[0] + "=" + words[1]]
    return options


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: cad_vs_stl.py SSMESH WORK_DIR [CASE ...]")
    ssmesh, work = sys.argv[1], sys.argv[2]
    cases = sys.argv[3:] or CASES
    os.makedirs(work, exist_ok=True)
    print("| case | input | prisms/pyramids/tets | coverage | min dihedral | check_mesh | checkMesh | max skewness "
          "| wall nodes off the cylinder | time per stage (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for case in cases:
        stem = os.path.join(work, re.sub(r"[?=&]", "_", case))
        for ext in ("step", "stl"):
            subprocess.run([ssmesh, "gallery", case, "-o", stem + "." + ext], stdout=subprocess.DEVNULL, check=True)
        cylinder = cylinder_of_step(stem + ".step")
        options = gallery_options(ssmesh, case)
        for ext in ("step", "stl"):
            source = stem + "." + ext
            r = run_case(ssmesh, work, case + "." + ext, [], options, source)
            surface = stem + "_" + ext + "_surface.stl"
            subprocess.run([ssmesh, "mesh", source, "--stop-after", "surface", "-o", surface] + options,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            off = distance_off(surface, "cylinder", cylinder) if os.path.exists(surface) else float("nan")
            if r["exit"] != 0:
                print("| %s | %s | exit %d: %s | | | | | | | |" % (case, ext, r["exit"], r["error"][:160]), flush=True)
            else:
                print("| %s | %s | %s | %s | %s | %s | %s | %s | %.1e | %s |" %
                      (case, ext.upper(), r["cells"], r["coverage"], r["min_dihedral"], r["check"], r["checkMesh"],
                       r.get("skewness", "-"), off, r["times"]), flush=True)


if __name__ == "__main__":
    main()
