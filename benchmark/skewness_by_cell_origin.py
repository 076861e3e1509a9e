#!/usr/bin/env python3
# Where the skew faces of a hybrid mesh are: OpenFOAM's face skewness (the
# distance from a face's centre to where the line between its two cell
# centres crosses it, over the face's extent in that direction; checkMesh
# fails a mesh with a face above 4) of every interior face of a VTU written by
# `ssmesh mesh`, and of every boundary face (against the owner's centre),
# computed as checkMesh computes it (face and cell centres from the triangle
# and pyramid decompositions), broken down by the origin of the
# two cells (layer prism, layer pyramid or tetrahedron of a collapsed column,
# fill tetrahedron, and the layer number), with the worst faces listed with
# their centre.
#
# Usage: /usr/bin/python3 skewness_by_cell_origin.py MESH.vtu [--worst N]
# Needs numpy and meshio (Debian's python3-numpy, python3-meshio).
import sys
from collections import defaultdict

import meshio
import numpy as np

REGIONS = {0: "layer", 1: "transition", 2: "fill"}
FACES = {
    "tetra": [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)],
    "pyramid": [(0, 1, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
}
NAMES = {"tetra": "tet", "pyramid": "pyramid", "wedge": "prism"}


def face_geometry(q):
    """OpenFOAM's face centre and area vector of polygon q (k x 3)."""
    if len(q) == 3:
        return q.mean(axis=0), 0.5 * np.cross(q[1] - q[0], q[2] - q[0])
    estimate = q.mean(axis=0)
    total = np.zeros(3)
    centre = np.zeros(3)
    area_sum = 0.0
    normals = []
    for i in range(len(q)):
        a, b = q[i], q[(i + 1) % len(q)]
        n = np.cross(b - a, estimate - a)
        normals.append((n, (a + b + estimate) / 3))
        total += n
    total_hat = total / (np.linalg.norm(total) + 1e-300)
    for n, c in normals:
        a = np.dot(n, total_hat)
        centre += a * c
        area_sum += a
    return centre / area_sum, 0.5 * total


def main():
    args = sys.argv[1:]
    worst = 10
    if "--worst" in args:
        i = args.index("--worst")
        worst = int(args[i + 1])
        del args[i : i + 2]
    mesh = meshio.read(args[0])
    points = mesh.points
    region_data = mesh.cell_data.get("region")
    layer_data = mesh.cell_data.get("layer")
    cells = []  # (type, vertices, region, layer)
    for block, block_cells in enumerate(mesh.cells):
        if block_cells.type not in FACES:
            continue
        for k, vertices in enumerate(block_cells.data):
            region = int(region_data[block][k]) if region_data is not None else -1
            layer = int(layer_data[block][k]) if layer_data is not None else 0
            cells.append((block_cells.type, vertices, region, layer))
    # cell centres as OpenFOAM computes them
    centres = np.zeros((len(cells), 3))
    owners = {}
    face_list = []
    for c, (kind, vertices, _, _) in enumerate(cells):
        geometry = []
        for f in FACES[kind]:
            q = points[[vertices[i] for i in f]]
            geometry.append(face_geometry(q))
        estimate = np.mean([g[0] for g in geometry], axis=0)
        volume = 0.0
        centre = np.zeros(3)
        for fc, fa in geometry:
            v = abs(np.dot(fa, fc - estimate)) / 3
            volume += v
            centre += v * (0.75 * fc + 0.25 * estimate)
        centres[c] = centre / volume if volume > 0 else estimate
        for f in FACES[kind]:
            key = tuple(sorted(int(vertices[i]) for i in f))
            if key in owners:
                face_list.append((owners.pop(key), c, [int(vertices[i]) for i in f]))
            else:
                owners[key] = c
    rows = []
    for own, nei, f in face_list:
        q = points[f]
        fc, fa = face_geometry(q)
        cpf = fc - centres[own]
        d = centres[nei] - centres[own]
        sv = cpf - (np.dot(fa, cpf) / (np.dot(fa, d) + 1e-300)) * d
        sv_hat = sv / (np.linalg.norm(sv) + 1e-300)
        fd = 0.2 * np.linalg.norm(d) + 1e-300
        for p in q:
            fd = max(fd, abs(np.dot(sv_hat, p - fc)))
        rows.append((np.linalg.norm(sv) / fd, own, nei, fc))
    # boundary faces, as checkMesh judges them: the owner's centre against the face's normal line
    patch_data = mesh.cell_data.get("patch")
    for block, block_cells in enumerate(mesh.cells):
        if block_cells.type not in ("triangle", "quad"):
            continue
        for k, vertices in enumerate(block_cells.data):
            key = tuple(sorted(int(v) for v in vertices))
            own = owners.get(key)
            if own is None:
                continue
            q = points[vertices]
            fc, fa = face_geometry(q)
            cpf = fc - centres[own]
            normal = fa / (np.linalg.norm(fa) + 1e-300)
            d = normal * np.dot(normal, cpf)
            sv = cpf - (np.dot(fa, cpf) / (np.dot(fa, d) + 1e-300)) * d
            sv_hat = sv / (np.linalg.norm(sv) + 1e-300)
            fd = 0.4 * np.linalg.norm(d) + 1e-300
            for p in q:
                fd = max(fd, abs(np.dot(sv_hat, p - fc)))
            patch = int(patch_data[block][k]) if patch_data is not None else -1
            rows.append((np.linalg.norm(sv) / fd, own, -1 - patch, fc))
    rows.sort(key=lambda r: -r[0])

    def origin(c):
        if c < 0:
            return f"boundary (patch {-1 - c})"
        kind, _, region, layer = cells[c]
        where = REGIONS.get(region, "?")
        return f"{where} {NAMES[kind]}" + (f" (layer {layer})" if region == 0 else "")

    by_pair = defaultdict(lambda: [0, 0.0])
    for s, own, nei, _ in rows:
        if s > 4:
            pair = " / ".join(sorted((origin(own).split(" (")[0], origin(nei).split(" (")[0])))
            by_pair[pair][0] += 1
            by_pair[pair][1] = max(by_pair[pair][1], s)
    print(f"{args[0]}: {len(cells)} cells, {len(rows)} faces, max skewness {rows[0][0]:.3f}, "
          f"{sum(1 for r in rows if r[0] > 4)} above 4 (checkMesh's limit)")
    for pair, (count, top) in sorted(by_pair.items(), key=lambda e: -e[1][0]):
        print(f"  {count:6d} faces above 4 between {pair} (max {top:.2f})")
    for s, own, nei, fc in rows[:worst]:
        print(f"  skewness {s:8.3f} at ({fc[0]:.5g}, {fc[1]:.5g}, {fc[2]:.5g}): {origin(own)} | {origin(nei)}")


if __name__ == "__main__":
    main()
