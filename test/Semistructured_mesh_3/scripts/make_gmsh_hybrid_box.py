#!/usr/bin/env python3
# Makes a small hybrid mesh of the unit cube with Gmsh itself, to test our
# reader on files written by Gmsh: two layers of prisms on the floor (an
# extruded triangulation), tetrahedra above, and pyramids under the ceiling
# (Gmsh builds them where tetrahedra meet its recombined quadrangles).
# Physical surfaces: wall (floor), top (ceiling), sides; physical volume fluid.
#
# usage: make_gmsh_hybrid_box.py OUTPUT.msh VERSION(2.2|4.1) BINARY(0|1) [OPTION=VALUE ...]
# OPTION is a Gmsh mesh option without its "Mesh." prefix, e.g. SaveAll=1 or
# SaveParametric=1. Exit code 3 when the gmsh module is missing.
import sys

try:
    import gmsh
except ImportError:
    print("missing python module gmsh")
    sys.exit(3)

output, version, binary = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("hybrid_box")
geo = gmsh.model.geo
corners = [geo.addPoint(x, y, 0, 0.5) for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]]
lines = [geo.addLine(corners[i], corners[(i + 1) % 4]) for i in range(4)]
floor = geo.addPlaneSurface([geo.addCurveLoop(lines)])
layers = geo.extrude([(2, floor)], 0, 0, 0.2, numElements=[2], recombine=True)
rest = geo.extrude([(2, layers[0][1])], 0, 0, 0.8)
ceiling = rest[0][1]
sides = [e[1] for e in layers[2:]] + [e[1] for e in rest[2:]]
geo.synchronize()
gmsh.model.mesh.setRecombine(2, ceiling)
gmsh.model.addPhysicalGroup(2, [floor], 1)
gmsh.model.setPhysicalName(2, 1, "wall")
gmsh.model.addPhysicalGroup(2, [ceiling], 2)
gmsh.model.setPhysicalName(2, 2, "top")
gmsh.model.addPhysicalGroup(2, sides, 3)
gmsh.model.setPhysicalName(2, 3, "sides")
gmsh.model.addPhysicalGroup(3, [layers[1][1], rest[1][1]], 4)
gmsh.model.setPhysicalName(3, 4, "fluid")
gmsh.model.mesh.generate(3)
gmsh.option.setNumber("Mesh.MshFileVersion", version)
gmsh.option.setNumber("Mesh.Binary", binary)
for option in sys.argv[4:]:
    name, value = option.split("=")
    gmsh.option.setNumber("Mesh." + name, float(value))
gmsh.write(output)
gmsh.finalize()
