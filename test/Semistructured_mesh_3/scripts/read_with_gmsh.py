#!/usr/bin/env python3
# Reads a mesh file with Gmsh's own Python module, so that a test can compare
# what Gmsh sees in our files with what we wrote. Prints one fact per line:
#   count <gmsh element type> <number of elements>
#   min_jacobian <gmsh element type> <smallest Jacobian determinant at the
#                element barycenters> (volume elements only: negative means
#                the vertex order is inverted in Gmsh's convention)
#   physical <dimension> <tag> <name>
# usage: read_with_gmsh.py MESH_FILE. Exit code 3 when the gmsh module is missing.
import sys

try:
    import gmsh
except ImportError:
    print("missing python module gmsh")
    sys.exit(3)

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(sys.argv[1])
for element_type in gmsh.model.mesh.getElementTypes():
    name, dimension, order, number_of_nodes, local_nodes, _ = gmsh.model.mesh.getElementProperties(element_type)
    tags, _ = gmsh.model.mesh.getElementsByType(element_type)
    print("count", element_type, len(tags))
    if dimension == 3 and len(tags) > 0:
        barycenter = [sum(local_nodes[i::dimension]) / number_of_nodes for i in range(dimension)]
        _, determinants, _ = gmsh.model.mesh.getJacobians(element_type, barycenter)
        print("min_jacobian", element_type, repr(min(determinants)))
for dimension, tag in gmsh.model.getPhysicalGroups():
    print("physical", dimension, tag, gmsh.model.getPhysicalName(dimension, tag))
gmsh.finalize()
