// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of remove_invalid_prisms(), made with the package's
// macro (see named_parameters.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECK_NAMED_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECK_NAMED_PARAMETERS_H

#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

CGAL_SSM3_ADD_NAMED_PARAMETER(max_prism_twist_angle)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_prism_skew_angle)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_prism_aspect_ratio)
CGAL_SSM3_ADD_NAMED_PARAMETER(min_split_dihedral_angle)
CGAL_SSM3_ADD_NAMED_PARAMETER(neighbour_rings)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_layer_step)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_face_skewness)
CGAL_SSM3_ADD_NAMED_PARAMETER(parallel_prism_checks)
CGAL_SSM3_ADD_NAMED_PARAMETER(min_thinning_fraction)

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECK_NAMED_PARAMETERS_H
