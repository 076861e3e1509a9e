// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Defect_collector: counts every defect and keeps the message of the first
// few of each kind. A message is built only when it is kept, so a mesh with
// millions of bad cells costs no millions of strings.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_DEFECT_COLLECTOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_DEFECT_COLLECTOR_H

#include <CGAL/Semistructured_mesh_3/Mesh_check_report.h>

#include <cstddef>
#include <string>
#include <utility>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

class Defect_collector
{
public:
  Defect_collector(Mesh_check_report& report, std::size_t max_listed) : report_(report), max_listed_(max_listed) {}

  /// Counts one defect of kind `kind`; `message()` returns its text.
  template <class MessageMaker>
  void add(Defect_kind kind, MessageMaker&& message)
  {
    std::size_t& count = report_.defect_counts[std::size_t(kind)];
    if(count < max_listed_)
      report_.defects.push_back(Defect{kind, std::string(message())});
    ++count;
  }

  std::size_t count(Defect_kind kind) const { return report_.count(kind); }
  std::size_t number_of_defects() const { return report_.number_of_defects(); }

private:
  Mesh_check_report& report_;
  std::size_t max_listed_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_DEFECT_COLLECTOR_H
