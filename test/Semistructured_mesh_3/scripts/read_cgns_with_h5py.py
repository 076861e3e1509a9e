#!/usr/bin/env python3
# Reads a CGNS file as the HDF5 tree it is (the CGNS/HDF5 mapping: a group per
# node with attributes "label" and "type", its data in the dataset " data"),
# with h5py and numpy and without the CGNS library, so that a test can check
# our CGNS writer with a reader that shares no code with it. Prints one fact
# per line:
#   zone <vertices> <cells>
#   cells <TETRA_4|PYRA_5|PENTA_6> <count>
#   min_volume <type> <smallest signed volume>   total_volume <sum>
#   faces <section name> <count>        (TRI_3, QUAD_4 and MIXED sections)
#   bc <name> <type> <family> <first> <last>   (boundary conditions over a PointRange)
#   family <name>                        (Family_t nodes of the base)
# usage: read_cgns_with_h5py.py FILE.cgns. Exit code 3 when h5py or numpy is missing.
import sys

try:
    import h5py
    import numpy as np
except ImportError:
    print("missing python module h5py or numpy")
    sys.exit(3)

TYPES = {5: "TRI_3", 7: "QUAD_4", 10: "TETRA_4", 12: "PYRA_5", 14: "PENTA_6", 20: "MIXED"}
NODES = {5: 3, 7: 4, 10: 4, 12: 5, 14: 6}


def label(node):
    return node.attrs["label"].tobytes().decode().rstrip("\0")


def data(node):
    return np.asarray(node[" data"]) if " data" in node else None


def text(node):
    return data(node).tobytes().decode().rstrip("\0")


def children(node, wanted):
    return [(name, child) for name, child in node.items() if isinstance(child, h5py.Group) and label(child) == wanted]


def tet(a, b, c, d):
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def volumes(kind, p):
    if kind == "TETRA_4":
        return tet(p[0], p[1], p[2], p[3])
    if kind == "PYRA_5":
        return tet(p[0], p[1], p[2], p[4]) + tet(p[0], p[2], p[3], p[4])
    # PENTA_6: three tetrahedra of the wedge 0-1-2 / 3-4-5
    return tet(p[0], p[1], p[2], p[3]) + tet(p[1], p[2], p[3], p[4]) + tet(p[2], p[3], p[4], p[5])


f = h5py.File(sys.argv[1], "r")
(base_name, base), = children(f, "CGNSBase_t")
(zone_name, zone), = children(base, "Zone_t")
size = data(zone).reshape(-1)
print("zone", int(size[0]), int(size[1]))
(_, grid), = children(zone, "GridCoordinates_t")
xyz = np.stack([data(grid[axis]) for axis in ("CoordinateX", "CoordinateY", "CoordinateZ")], axis=1)
total = 0.0
for name, section in children(zone, "Elements_t"):
    code = int(data(section).reshape(-1)[0])
    kind = TYPES.get(code, str(code))
    first, last = data(section["ElementRange"]).reshape(-1)
    count = int(last - first + 1)
    connectivity = data(section["ElementConnectivity"]).reshape(-1).astype(np.int64)
    if kind in ("TETRA_4", "PYRA_5", "PENTA_6"):
        cells = connectivity.reshape(count, NODES[code]) - 1
        v = volumes(kind, [xyz[cells[:, i]] for i in range(NODES[code])])
        total += float(v.sum())
        print("cells", kind, count)
        print("min_volume", kind, repr(float(v.min())))
    else:
        print("faces", name, count)
print("total_volume", repr(total))
for bcs_name, bcs in children(zone, "ZoneBC_t"):
    for name, bc in children(bcs, "BC_t"):
        family = [text(node) for _, node in children(bc, "FamilyName_t")]
        first, last = data(bc["PointRange"]).reshape(-1)
        print("bc", name, text(bc), family[0] if family else "-", int(first), int(last))
for name, family in children(base, "Family_t"):
    print("family", name)
