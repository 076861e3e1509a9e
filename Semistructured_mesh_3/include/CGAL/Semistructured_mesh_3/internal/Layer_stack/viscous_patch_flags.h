// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The viscous patches by id, from their names: what every layer stage starts
// from (the normals, the inflation, the patch re-triangulation).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_VISCOUS_PATCH_FLAGS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_VISCOUS_PATCH_FLAGS_H

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Patch flags from names; every name must be a patch of `names`
/// (`function` names the caller in the error).
inline std::vector<bool> viscous_patch_flags(const std::vector<std::string>& names,
                                             const std::vector<std::string>& viscous, const char* function)
{
  std::vector<bool> flags(names.size(), false);
  for(const std::string& v : viscous) {
    const auto found = std::find(names.begin(), names.end(), v);
    if(found == names.end()) {
      std::string known;
      for(const std::string& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw Input_error(std::string(function) + ": viscous patch '" + v + "' does not exist (patches: " + known +
                        ")");
    }
    flags[std::size_t(found - names.begin())] = true;
  }
  return flags;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_VISCOUS_PATCH_FLAGS_H
