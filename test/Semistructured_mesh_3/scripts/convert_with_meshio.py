#!/usr/bin/env python3
# Converts a mesh file with meshio, so that a test can read a .msh that meshio
# (not Gmsh, not us) wrote. Boundary faces keep their patch: the "patch" cell
# data of our .vtu files becomes the Gmsh physical tag patch + 1 (volume cells
# in no physical group); each cell block is an entity of its own.
# usage: convert_with_meshio.py INPUT.vtu OUTPUT.msh FORMAT(gmsh|gmsh22) BINARY(0|1)
# Exit code 3 when meshio or numpy is missing.
import sys

try:
    import meshio
    import numpy as np
except ImportError:
    print("missing python module meshio or numpy")
    sys.exit(3)

source, output, file_format, binary = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
mesh = meshio.read(source)
# One cell block per (cell type, patch): MSH 4.1 stores one entity per block.
blocks, physical, geometrical = [], [], []
for block, patch in zip(mesh.cells, mesh.cell_data["patch"]):
    patch = np.asarray(patch)
    for p in np.unique(patch):
        blocks.append((block.type, np.asarray(block.data)[patch == p]))
        count = int((patch == p).sum())
        physical.append(np.full(count, p + 1 if p >= 0 else 0, dtype=np.int32))
        # meshio wants one entity per block: number them in block order
        geometrical.append(np.full(count, len(blocks), dtype=np.int32))
converted = meshio.Mesh(
    mesh.points,
    blocks,
    cell_data={"gmsh:physical": physical, "gmsh:geometrical": geometrical},
    field_data={name: np.array([int(value[0]) + 1, 2]) for name, value in mesh.field_data.items()},
    # MSH 4.1 needs the entity of every node: all of them in the volume entity.
    point_data={"gmsh:dim_tags": np.tile(np.array([3, 1], dtype=np.int32), (len(mesh.points), 1))},
)
meshio.write(output, converted, file_format=file_format, binary=binary)
