// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of make_semistructured_mesh_3() (the stages' own tags
// are in named_parameters.h and layer_named_parameters.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_NAMED_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_NAMED_PARAMETERS_H

#include <CGAL/Semistructured_mesh_3/internal/layer_named_parameters.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

// ---- make_semistructured_mesh_3() ------------------------------------------
CGAL_SSM3_ADD_NAMED_PARAMETER(viscous_patches)
CGAL_SSM3_ADD_NAMED_PARAMETER(tetrahedra_only)

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_NAMED_PARAMETERS_H
