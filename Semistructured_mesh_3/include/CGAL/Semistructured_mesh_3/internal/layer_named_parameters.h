// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of compute_quasinormals() and inflate_layers(), made
// with the package's macro (see named_parameters.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_NAMED_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_NAMED_PARAMETERS_H

#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

// ---- compute_quasinormals() -------------------------------------------------
CGAL_SSM3_ADD_NAMED_PARAMETER(edge_smoothing_iterations)
CGAL_SSM3_ADD_NAMED_PARAMETER(surface_smoothing_iterations)
CGAL_SSM3_ADD_NAMED_PARAMETER(smoothing_weight)
CGAL_SSM3_ADD_NAMED_PARAMETER(sharp_edge_angle)

// ---- inflate_layers() -------------------------------------------------------
CGAL_SSM3_ADD_NAMED_PARAMETER(number_of_layers)
CGAL_SSM3_ADD_NAMED_PARAMETER(first_layer_height)
CGAL_SSM3_ADD_NAMED_PARAMETER(growth_ratio)
CGAL_SSM3_ADD_NAMED_PARAMETER(total_thickness)
CGAL_SSM3_ADD_NAMED_PARAMETER(patch_layer_specs)
CGAL_SSM3_ADD_NAMED_PARAMETER(thickness_factors)
CGAL_SSM3_ADD_NAMED_PARAMETER(automatic_thickness)
CGAL_SSM3_ADD_NAMED_PARAMETER(gap_fraction)
CGAL_SSM3_ADD_NAMED_PARAMETER(quasinormals)
CGAL_SSM3_ADD_NAMED_PARAMETER(layer_transition_ratio)

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_NAMED_PARAMETERS_H
