#!/usr/bin/env python3
# Every gallery case meshed end to end by `ssmesh mesh` (hybrid, then
# --tets-only), written as an OpenFOAM case and judged by OpenFOAM's
# checkMesh; prints one table row per run (surface triangles, cells by type,
# coverage, least dihedral angle, our exact check, checkMesh's verdict and
# largest skewness, time per stage). test_gallery_end_to_end asserts the
# same verdicts; this script gathers the figures. A CASE may be a whole
# specification (`box_cylinder?merged=1`); --merged runs every case also with
# its patches merged by kind, --hybrid-only skips the --tets-only runs.
#
# Usage: gallery_end_to_end.py SSMESH WORK_DIR [--merged] [--hybrid-only] [CASE ...] [-- SSMESH_OPTIONS ...]
# checkMesh must be on PATH (Debian's openfoam package; WM_PROJECT_DIR is set
# to /usr/share/openfoam if unset).
import os
import re
import subprocess
import sys
import time

ALL_CASES = ["box_cylinder", "leaned_cylinder", "flat_plate", "cylinder_slab", "annular_cascade",
             "turbine_vane", "half_nacelle", "transition_duct", "lobed_mixer", "wing_pylon_nacelle",
             "pipe_bend", "two_spheres", "cylinder_near_floor", "slotted_wing", "cylinder_wake",
             "sphere_farfield"]


def field(pattern, text, default="-"):
    m = re.search(pattern, text, re.MULTILINE)
    return m.group(1) if m else default


def run_case(ssmesh, work, case, variant, options, source=None):
    """Meshes gallery:CASE (or the file SOURCE, named CASE in the table) into an OpenFOAM case, judged by checkMesh."""
    out = os.path.join(work, re.sub(r"[?=&./]", "_", case) + ("_tets" if variant else "")) + "/"
    start = time.time()
    p = subprocess.run([ssmesh, "mesh", source or "gallery:" + case, "-o", out] + variant + options,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - start
    text = p.stdout
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "ssmesh.log"), "w") as log:  # the whole report, for what the table leaves out
        log.write(text)
    row = {"case": case + (" tets-only" if variant else ""), "exit": p.returncode, "wall": wall}
    row["surface"] = field(r"^\s+surface\s+(\d+) triangles", text)
    cells = re.search(r"^\s+cells\s+(\d+) prisms, (\d+) pyramids, (\d+) tetrahedra", text, re.MULTILINE)
    row["cells"] = "/".join(cells.groups()) if cells else "-"
    row["coverage"] = field(r"^\s+coverage\s+([\d.]+%)", text, "-" if p.returncode else "n/a")
    dihedrals = [float(x) for x in re.findall(r"^\s+(?:prism|pyramid|tetrahedron)\s+dihedral ([\d.]+)", text, re.MULTILINE)]
    row["min_dihedral"] = "%.1f" % min(dihedrals) if dihedrals else "-"
    row["check"] = "valid" if "valid (exact)" in text else "error"
    row["times"] = field(r"^\s+time \(s\)\s+(.*)$", text)
    row["error"] = field(r"error: (.*)$", text, "")
    row["checkMesh"] = "-"
    if p.returncode == 0:
        env = dict(os.environ)
        env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
        c = subprocess.run(["checkMesh", "-case", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, env=env)
        if "Mesh OK." in c.stdout:
            row["checkMesh"] = "Mesh OK"
        else:
            row["checkMesh"] = field(r"(Failed \d+ mesh checks)", c.stdout, "checkMesh failed")
        row["skewness"] = field(r"Max skewness = ([\d.e+-]+)", c.stdout)
    return row


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__ or "usage: gallery_end_to_end.py SSMESH WORK_DIR [CASE ...] [-- OPTIONS ...]")
    ssmesh, work = sys.argv[1], sys.argv[2]
    rest = sys.argv[3:]
    options = []
    if "--" in rest:
        options = rest[rest.index("--") + 1:]
        rest = rest[:rest.index("--")]
    merged = "--merged" in rest
    hybrid_only = "--hybrid-only" in rest
    rest = [a for a in rest if a not in ("--merged", "--hybrid-only")]
    cases = rest or ALL_CASES
    if merged:
        cases = [c for case in cases for c in (case, case + "?merged=1")]
    os.makedirs(work, exist_ok=True)
    print("| case | surface triangles | prisms/pyramids/tets | coverage | min dihedral | check_mesh | checkMesh | "
          "max skewness | time per stage (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case in cases:
        for variant in ([], ["--tets-only"])[: 1 if hybrid_only else 2]:
            r = run_case(ssmesh, work, case, variant, options)
            if r["exit"] != 0:
                print("| %s | %s | - | - | - | exit %d: %s | - | - | wall %.1f |" %
                      (r["case"], r["surface"], r["exit"], r["error"][:160], r["wall"]), flush=True)
            else:
                print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" %
                      (r["case"], r["surface"], r["cells"], r["coverage"], r["min_dihedral"], r["check"],
                       r["checkMesh"], r.get("skewness", "-"), r["times"]), flush=True)


if __name__ == "__main__":
    main()
