// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_gmsh(): Gmsh MSH 4.1 or 2.2, ASCII. Each patch becomes a
// named physical surface (tag = patch id + 1) and, in 4.1, a surface entity of
// its own; all cells go into one volume entity in the physical volume "fluid"
// (tag = number of patches + 1, so that no tag is shared between dimensions:
// gmshToFoam keys patch names by tag alone). Hybrid_mesh_3's vertex order is
// Gmsh's (tetrahedron, pyramid, prism: Gmsh manual, "Node ordering"), so
// vertices are copied unchanged.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_WRITER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>

#include <algorithm>
#include <array>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

enum class Gmsh_element_code : int { triangle = 2, quadrangle = 3, tetrahedron = 4, prism = 6, pyramid = 7 };

template <class GT> class Gmsh_writer
{
public:
  using Mesh = Hybrid_mesh_3<GT>;

  Gmsh_writer(std::ostream& os, const Mesh& mesh) : out_(os), mesh_(mesh)
  {
    check_mesh_for_writing(mesh, "write_gmsh");
    // A physical name sits between double quotes on one line.
    check_patch_names(mesh, "write_gmsh", "\"");
    if(mesh.number_of_patches() > std::size_t(std::numeric_limits<int>::max() - 2))
      throw Input_error("write_gmsh: too many patches");
    const std::size_t P = mesh.number_of_patches();
    triangles_of_patch_.resize(P);
    quadrilaterals_of_patch_.resize(P);
    for(std::size_t f = 0; f < mesh.boundary_triangles().size(); ++f)
      triangles_of_patch_[std::size_t(mesh.boundary_triangles()[f].patch)].push_back(f);
    for(std::size_t f = 0; f < mesh.boundary_quadrilaterals().size(); ++f)
      quadrilaterals_of_patch_[std::size_t(mesh.boundary_quadrilaterals()[f].patch)].push_back(f);
    fluid_tag_ = P + 1;
  }

  void write_4_1()
  {
    out_ << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    write_physical_names();
    write_entities();
    const std::size_t N = mesh_.number_of_vertices();
    out_ << "$Nodes\n";
    if(N == 0)
      out_ << "0 0 0 0\n";
    else {
      out_ << "1 " << N << " 1 " << N << "\n3 1 0 " << N << '\n';
      for(std::size_t v = 1; v <= N; ++v)
        out_ << v << '\n';
      write_coordinates(false);
    }
    out_ << "$EndNodes\n";

    std::size_t blocks = 0;
    for(std::size_t p = 0; p < mesh_.number_of_patches(); ++p)
      blocks += std::size_t(!triangles_of_patch_[p].empty()) + std::size_t(!quadrilaterals_of_patch_[p].empty());
    blocks += std::size_t(!mesh_.tetrahedra().empty()) + std::size_t(!mesh_.pyramids().empty()) +
              std::size_t(!mesh_.prisms().empty());
    const std::size_t E = mesh_.number_of_boundary_faces() + mesh_.number_of_cells();
    out_ << "$Elements\n" << blocks << ' ' << E << ' ' << (E == 0 ? 0 : 1) << ' ' << E << '\n';
    std::size_t tag = 1;
    for(std::size_t p = 0; p < mesh_.number_of_patches(); ++p) {
      write_block(2, p + 1, Gmsh_element_code::triangle, mesh_.boundary_triangles(), triangles_of_patch_[p], tag);
      write_block(2, p + 1, Gmsh_element_code::quadrangle, mesh_.boundary_quadrilaterals(), quadrilaterals_of_patch_[p],
                  tag);
    }
    write_block(3, 1, Gmsh_element_code::tetrahedron, mesh_.tetrahedra(), all(mesh_.tetrahedra()), tag);
    write_block(3, 1, Gmsh_element_code::pyramid, mesh_.pyramids(), all(mesh_.pyramids()), tag);
    write_block(3, 1, Gmsh_element_code::prism, mesh_.prisms(), all(mesh_.prisms()), tag);
    out_ << "$EndElements\n";
  }

  void write_2_2()
  {
    out_ << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    write_physical_names();
    out_ << "$Nodes\n" << mesh_.number_of_vertices() << '\n';
    write_coordinates(true);
    out_ << "$EndNodes\n";
    out_ << "$Elements\n" << mesh_.number_of_boundary_faces() + mesh_.number_of_cells() << '\n';
    std::size_t tag = 1;
    auto faces = [&](const auto& faces, Gmsh_element_code code) {
      for(const auto& face : faces) {
        // element tag, type, 2 tags: physical, elementary
        out_ << tag++ << ' ' << int(code) << " 2 " << face.patch + 1 << ' ' << face.patch + 1;
        for(Vertex_index v : face.vertices)
          out_ << ' ' << v + std::size_t(1);
        out_ << '\n';
      }
    };
    faces(mesh_.boundary_triangles(), Gmsh_element_code::triangle);
    faces(mesh_.boundary_quadrilaterals(), Gmsh_element_code::quadrangle);
    auto cells = [&](const auto& cells, Gmsh_element_code code) {
      for(const auto& cell : cells) {
        out_ << tag++ << ' ' << int(code) << " 2 " << fluid_tag_ << " 1";
        for(Vertex_index v : cell.vertices)
          out_ << ' ' << v + std::size_t(1);
        out_ << '\n';
      }
    };
    cells(mesh_.tetrahedra(), Gmsh_element_code::tetrahedron);
    cells(mesh_.pyramids(), Gmsh_element_code::pyramid);
    cells(mesh_.prisms(), Gmsh_element_code::prism);
    out_ << "$EndElements\n";
  }

private:
  template <class Elements> static std::vector<std::size_t> all(const Elements& elements)
  {
    std::vector<std::size_t> indices(elements.size());
    for(std::size_t i = 0; i < indices.size(); ++i)
      indices[i] = i;
    return indices;
  }

  void write_physical_names()
  {
    out_ << "$PhysicalNames\n" << mesh_.number_of_patches() + 1 << '\n';
    for(std::size_t p = 0; p < mesh_.number_of_patches(); ++p)
      out_ << "2 " << p + 1 << " \"" << mesh_.patch_names()[p] << "\"\n";
    out_ << "3 " << fluid_tag_ << " \"fluid\"\n$EndPhysicalNames\n";
  }

  void write_coordinates(bool with_tags)
  {
    std::size_t v = 1;
    for(const auto& p : mesh_.points()) {
      if(with_tags)
        out_ << v++ << ' ';
      out_ << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
    }
  }

  // The bounding box of the vertices of some elements, as "minX minY minZ maxX maxY maxZ".
  template <class Elements>
  void extend_box(std::array<double, 6>& box, const Elements& elements, const std::vector<std::size_t>& which)
  {
    for(std::size_t e : which)
      for(Vertex_index v : elements[e].vertices) {
        const auto& p = mesh_.point(v);
        const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
        for(int i = 0; i < 3; ++i) {
          box[std::size_t(i)] = std::min(box[std::size_t(i)], c[i]);
          box[std::size_t(i + 3)] = std::max(box[std::size_t(i + 3)], c[i]);
        }
      }
  }

  void write_box(std::array<double, 6> box)
  {
    if(box[0] > box[3]) // nothing in it
      box = {0, 0, 0, 0, 0, 0};
    for(double c : box)
      out_ << ' ' << c;
  }

  void write_entities()
  {
    const std::size_t P = mesh_.number_of_patches();
    const bool has_volume = mesh_.number_of_cells() > 0;
    out_ << "$Entities\n0 0 " << P << ' ' << (has_volume ? 1 : 0) << '\n';
    const double inf = std::numeric_limits<double>::infinity();
    for(std::size_t p = 0; p < P; ++p) {
      std::array<double, 6> box{inf, inf, inf, -inf, -inf, -inf};
      extend_box(box, mesh_.boundary_triangles(), triangles_of_patch_[p]);
      extend_box(box, mesh_.boundary_quadrilaterals(), quadrilaterals_of_patch_[p]);
      out_ << p + 1;
      write_box(box);
      out_ << " 1 " << p + 1 << " 0\n"; // one physical tag, no bounding curves
    }
    if(has_volume) {
      std::array<double, 6> box{inf, inf, inf, -inf, -inf, -inf};
      for(const auto& p : mesh_.points()) {
        const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
        for(int i = 0; i < 3; ++i) {
          box[std::size_t(i)] = std::min(box[std::size_t(i)], c[i]);
          box[std::size_t(i + 3)] = std::max(box[std::size_t(i + 3)], c[i]);
        }
      }
      out_ << 1;
      write_box(box);
      out_ << " 1 " << fluid_tag_ << ' ' << P;
      for(std::size_t p = 0; p < P; ++p)
        out_ << ' ' << p + 1;
      out_ << '\n';
    }
    out_ << "$EndEntities\n";
  }

  template <class Elements>
  void write_block(int dimension, std::size_t entity, Gmsh_element_code code, const Elements& elements,
                   const std::vector<std::size_t>& which, std::size_t& tag)
  {
    if(which.empty())
      return;
    out_ << dimension << ' ' << entity << ' ' << int(code) << ' ' << which.size() << '\n';
    for(std::size_t e : which) {
      out_ << tag++;
      for(Vertex_index v : elements[e].vertices)
        out_ << ' ' << v + std::size_t(1);
      out_ << '\n';
    }
  }

  Text_writer out_;
  const Mesh& mesh_;
  std::vector<std::vector<std::size_t>> triangles_of_patch_, quadrilaterals_of_patch_;
  std::size_t fluid_tag_ = 1;
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_WRITER_H
