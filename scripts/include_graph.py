#!/usr/bin/env python3
"""Include graph of the package by folder.

Prints, for every folder of Semistructured_mesh_3/include/CGAL/Semistructured_mesh_3
(the public headers are "public", internal/X is "X", IO/ is "IO"), the folders its
headers include, and flags an edge from one stage's internals into another
stage's internals.  Shared folders (Geometry, Layer_stack, the parameter list,
the public headers) may be included by any stage.

  scripts/include_graph.py            the graph and the violations
  scripts/include_graph.py --check    exit 1 when a stage includes another's internals
  scripts/include_graph.py --dot      the graph in Graphviz form
"""
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                    "Semistructured_mesh_3", "include", "CGAL")
PKG = "Semistructured_mesh_3"

# Folders every stage may include: the public headers, the shared exact
# geometry (predicates, cell splits, spatial search), the B-rep's queries, the
# size field (read by the surface stage and the fill alike), the
# layer-stack types, the readers and the input validation, and the one list of
# named parameters. Every other folder is one stage's engine.
SHARED = {"public", "Geometry", "Brep", "Layer_stack", "Sizing", "parameters", "IO"}

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](CGAL/[^>"]+)[>"]')


def folder_of(rel):
    """Folder name of a header path relative to include/CGAL."""
    parts = rel.split("/")
    if parts[0] != PKG:
        # the package's own top-level headers, not CGAL's
        return "public" if len(parts) == 1 and os.path.exists(os.path.join(ROOT, rel)) else None
    parts = parts[1:]
    if len(parts) == 1:
        return "public"
    if parts[0] == "internal":
        return parts[1] if len(parts) > 2 else "parameters"
    if parts[0] == "IO":
        return "IO"
    return parts[0]


def main():
    edges = {}
    files = {}
    for dirpath, _, names in os.walk(ROOT):
        for name in names:
            if not name.endswith(".h"):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, ROOT).replace(os.sep, "/")
            src = folder_of(rel)
            if src is None:
                continue
            files[src] = files.get(src, 0) + 1
            with open(path, encoding="utf-8") as f:
                for line in f:
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    dst = folder_of(m.group(1)[len("CGAL/"):])
                    if dst is None or dst == src:
                        continue
                    edges.setdefault((src, dst), []).append((rel, m.group(1)))
    if "--dot" in sys.argv:
        print("digraph includes {")
        for (a, b) in sorted(edges):
            print(f'  "{a}" -> "{b}";')
        print("}")
        return 0
    bad = []
    for src in sorted(files):
        outs = sorted(b for (a, b) in edges if a == src)
        print(f"{src:24s} ({files[src]:2d} headers) -> {', '.join(outs) if outs else '-'}")
        for b in outs:
            if src not in ("public", "Pipeline") and b not in SHARED and src not in SHARED:
                bad.append((src, b))
            if src in SHARED - {"public", "IO"} and b not in SHARED:
                bad.append((src, b))
    # A public header parses its parameters and calls its own stage's engine:
    # it includes the internals of one stage at most (the pipeline's driver excepted).
    per_header = {}
    for (a, b), hits in edges.items():
        if a != "public" or b in SHARED:
            continue
        for rel, inc in hits:
            per_header.setdefault(rel, set()).add(b)
    for rel, stages in sorted(per_header.items()):
        if len(stages) > 1 and "Pipeline" not in stages:
            bad.append(("public", ", ".join(sorted(stages))))
            edges[("public", ", ".join(sorted(stages)))] = [(rel, "the internals of " + ", ".join(sorted(stages)))]
    # Cycles between two folders.
    cycles = sorted({tuple(sorted((a, b))) for (a, b) in edges if (b, a) in edges and "public" not in (a, b)})
    if bad:
        print("\nstage internals included by another stage:")
        for a, b in bad:
            for rel, inc in edges[(a, b)]:
                print(f"  {a} -> {b}: {rel} includes {inc}")
    if cycles:
        print("\ncycles between folders: " + "; ".join(f"{a} <-> {b}" for a, b in cycles))
    if not bad and not cycles:
        print("\nno stage includes another stage's internals; no cycle between folders")
    return 1 if ("--check" in sys.argv and (bad or cycles)) else 0


if __name__ == "__main__":
    sys.exit(main())
