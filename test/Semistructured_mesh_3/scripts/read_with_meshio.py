#!/usr/bin/env python3
# Reads a mesh file with meshio and measures it with numpy, so that a test can
# check our writers with an outside reader. Prints one fact per line:
#   count <meshio cell type> <number of cells>
#   min_volume <meshio cell type> <smallest signed volume> (volume cells)
#   total_volume <sum of the signed volumes of all volume cells>
#   field <name> / cell_data <name>: the FieldData and cell data arrays
# Signed volumes follow meshio's (= Gmsh's) vertex orders: tetrahedron
# positive, pyramid base counterclockwise seen from the apex, wedge bottom
# counterclockwise seen from the top. meshio converts VTK wedges (.vtu) to
# that order itself, but hands SU2 and Medit prisms over as stored, although
# both formats use VTK's wedge order (SU2's CPrism and MMG's prism face
# tables): for those two formats the wedges are reordered here.
# usage: read_with_meshio.py MESH_FILE FORMAT (vtu, su2, medit, gmsh).
# Exit code 3 when meshio or numpy is missing.
import sys

try:
    import meshio
    import numpy as np
except ImportError:
    print("missing python module meshio or numpy")
    sys.exit(3)

path, file_format = sys.argv[1], sys.argv[2]
mesh = meshio.read(path, file_format=file_format)
points = np.asarray(mesh.points, dtype=float)


def tetrahedron_volumes(a, b, c, d):
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def signed_volumes(cell_type, cells):
    p = [points[cells[:, i]] for i in range(cells.shape[1])]
    if cell_type == "tetra":
        return tetrahedron_volumes(p[0], p[1], p[2], p[3])
    if cell_type == "pyramid":
        return tetrahedron_volumes(p[0], p[1], p[2], p[4]) + tetrahedron_volumes(p[0], p[2], p[3], p[4])
    # wedge: three tetrahedra
    return (tetrahedron_volumes(p[0], p[1], p[2], p[5]) + tetrahedron_volumes(p[0], p[1], p[5], p[4])
            + tetrahedron_volumes(p[0], p[4], p[5], p[3]))


counts, smallest, total = {}, {}, 0.0
for block in mesh.cells:
    cells = np.asarray(block.data)
    counts[block.type] = counts.get(block.type, 0) + len(cells)
    if block.type in ("tetra", "pyramid", "wedge") and len(cells) > 0:
        if block.type == "wedge" and file_format in ("su2", "medit"):
            cells = cells[:, [0, 2, 1, 3, 5, 4]]
        volumes = signed_volumes(block.type, cells)
        smallest[block.type] = min(smallest.get(block.type, np.inf), volumes.min())
        total += volumes.sum()
for cell_type, count in counts.items():
    print("count", cell_type, count)
for cell_type, volume in smallest.items():
    print("min_volume", cell_type, repr(float(volume)))
print("total_volume", repr(float(total)))
for name in mesh.field_data:
    print("field", name)
for name in mesh.cell_data:
    print("cell_data", name)
