// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The error types of the package. Every exception it throws derives from
// `Semistructured_mesh_3::Error`, so a caller can catch them all at once, and
// the message always names the file, patch, element or option at fault.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_ERROR_H
#define CGAL_SEMISTRUCTURED_MESH_3_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// Base of every exception the package throws.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// \ingroup PkgSemistructuredMesh3Ref
/// The input is at fault: a malformed or unreadable file, a surface that is
/// open, non-manifold or self-intersecting, a NaN coordinate, a nonsense option.
/// The command-line program exits with code 2.
class Input_error : public Error
{
public:
  explicit Input_error(const std::string& what) : Error(what) {}
};

/// \ingroup PkgSemistructuredMesh3Ref
/// The input was acceptable but no valid mesh could be made from it (or a mesh
/// handed to a writer fails the validity check). The command-line program
/// exits with code 1.
class Meshing_error : public Error
{
public:
  explicit Meshing_error(const std::string& what) : Error(what) {}
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_ERROR_H
