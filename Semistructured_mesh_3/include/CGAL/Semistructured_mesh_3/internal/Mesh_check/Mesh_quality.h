// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality report: per cell type, per face (OpenFOAM's definitions, see
// Finite_volume_geometry.h) and per boundary layer. Measurements in doubles;
// they never decide validity.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_QUALITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_QUALITY_H

#include <CGAL/Semistructured_mesh_3/Quality_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Face_conformity.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {


/// The edges of a cell of `N` vertices, and the pairs of faces that meet at each.
template <int N>
struct Cell_edges
{
  int number = 0;
  std::array<std::array<int, 2>, 9> edge{};
  std::array<std::array<int, 2>, 9> faces{}; // the two local faces sharing the edge

  Cell_edges()
  {
    using Faces = Cell_faces<N>;
    auto size = [](int f) { return Faces::face[f][3] < 0 ? 3 : 4; };
    for(int f = 0; f < Faces::number_of_faces; ++f)
      for(int k = 0; k < size(f); ++k) {
        const int a = Faces::face[f][k], b = Faces::face[f][(k + 1) % size(f)];
        if(a > b) // each edge once: from the face that runs it downwards
          continue;
        for(int g = 0; g < Faces::number_of_faces; ++g)
          for(int j = 0; j < size(g); ++j)
            if(Faces::face[g][j] == b && Faces::face[g][(j + 1) % size(g)] == a) {
              edge[number] = {{a, b}};
              faces[number] = {{f, g}};
              ++number;
            }
      }
  }
};

template <class Mesh>
class Mesh_quality_computer
{
public:
  Mesh_quality_computer(const Mesh& mesh, const Element_status& status, const Face_adjacency& adjacency)
    : mesh_(mesh), status_(status), adjacency_(adjacency), numbering_(mesh)
  {
  }

  Quality_report run()
  {
    Quality_report report;
    report.computed = true;
    centres_.assign(numbering_.number_of_cells(), Vector_3d());
    volumes_.assign(numbering_.number_of_cells(), 0.0);
    std::map<int, Layer_quality> layers;
    for_each_cell_type([&](auto n) { measure_cells<decltype(n)::value>(report, layers); });
    for(const auto& entry : layers)
      report.layers.push_back(entry.second);
    measure_faces(report);
    return report;
  }

private:
  template <int N>
  void measure_cells(Quality_report& report, std::map<int, Layer_quality>& layers)
  {
    using Faces = Cell_faces<N>;
    static const Cell_edges<N> edges;
    Cell_type_quality& quality = report.of(cell_type_of(N));
    const auto& cells = mesh_.template cells<N>();
    for(std::size_t i = 0; i < cells.size(); ++i) {
      const std::size_t id = numbering_.template id<N>(i);
      if(!status_.cell_measurable(id))
        continue;
      const auto& cell = cells[i];
      std::array<Vector_3d, N> p;
      for(int k = 0; k < N; ++k)
        p[k] = Vector_3d::from_point(mesh_.point(cell.vertices[k]));

      std::array<Face_centre_and_area, Faces::number_of_faces> faces;
      for(int f = 0; f < Faces::number_of_faces; ++f) {
        std::array<Vector_3d, 4> q;
        const int size = Faces::face[f][3] < 0 ? 3 : 4;
        for(int k = 0; k < size; ++k)
          q[k] = p[Faces::face[f][k]];
        faces[f] = face_centre_and_area(q.data(), size);
      }
      const Cell_centre_and_volume cv = cell_centre_and_volume(faces.data(), Faces::number_of_faces);
      centres_[id] = cv.centre;
      volumes_[id] = cv.volume;

      double shortest = std::numeric_limits<double>::infinity(), longest = 0;
      for(int e = 0; e < edges.number; ++e) {
        const double length = (p[edges.edge[e][1]] - p[edges.edge[e][0]]).length();
        shortest = (std::min)(shortest, length);
        longest = (std::max)(longest, length);
        const Vector_3d& nf = faces[edges.faces[e][0]].area;
        const Vector_3d& ng = faces[edges.faces[e][1]].area;
        // The inner angle at the edge is 180 degrees minus the angle between the outward normals.
        const double angle = 180.0 - approximate_angle(nf, ng);
        quality.dihedral_angle.add(angle);
        if(N == 4) {
          const std::size_t bin =
            std::size_t(std::upper_bound(Quality_report::dihedral_bin_bounds.begin() + 1,
                                         Quality_report::dihedral_bin_bounds.end() - 1, angle) -
                        (Quality_report::dihedral_bin_bounds.begin() + 1));
          ++report.tetrahedron_dihedral_histogram[bin];
        }
      }

      double aspect_ratio;
      if(N == 4) {
        double total_area = 0;
        for(const auto& f : faces)
          total_area += f.area.length();
        const double inradius = 3.0 * cv.volume / total_area;
        aspect_ratio = inradius > 0 ? longest / (2.0 * std::sqrt(6.0) * inradius)
                                    : std::numeric_limits<double>::infinity();
      } else
        aspect_ratio = shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();

      ++quality.count;
      ++quality.count_by_region[std::size_t(cell.region)];
      quality.volume.add(cv.volume);
      quality.aspect_ratio.add(aspect_ratio);

      if(cell.region == Cell_region::boundary_layer) {
        Layer_quality& layer = layers[cell.layer];
        layer.layer = cell.layer;
        ++layer.number_of_cells;
        layer.volume.add(cv.volume);
        layer.aspect_ratio.add(aspect_ratio);
        if(N == 6)
          layer.height.add(((p[3] - p[0]).length() + (p[4] - p[1]).length() + (p[5] - p[2]).length()) / 3.0);
      }
    }
  }

  // The points of local face f of cell `id`, in its outward order.
  int face_points(std::size_t id, int f, std::array<Vector_3d, 4>& q) const
  {
    const Cell_vertices c = cell_vertices(mesh_, numbering_, id);
    auto fill = [&](auto faces_tag) {
      using Faces = decltype(faces_tag);
      const int size = Faces::face[f][3] < 0 ? 3 : 4;
      for(int k = 0; k < size; ++k)
        q[k] = Vector_3d::from_point(mesh_.point(c[Faces::face[f][k]]));
      return size;
    };
    switch(c.size) {
    case 4: return fill(Cell_faces<4>());
    case 5: return fill(Cell_faces<5>());
    default: return fill(Cell_faces<6>());
    }
  }

  void measure_faces(Quality_report& report)
  {
    const double severe_cosine = std::cos(70.0 / degrees_per_radian);
    double min_cosine = 1, sum_cosine = 0;
    for(const Interior_face& face : adjacency_.interior) {
      if(!status_.cell_measurable(face.owner) || !status_.cell_measurable(face.neighbour))
        continue;
      std::array<Vector_3d, 4> q;
      const int n = face_points(face.owner, face.owner_face, q);
      const Face_centre_and_area f = face_centre_and_area(q.data(), n);
      const Vector_3d &owner = centres_[face.owner], &neighbour = centres_[face.neighbour];
      const double cosine = face_orthogonality(owner, neighbour, f.area);
      ++report.number_of_interior_faces;
      min_cosine = (std::min)(min_cosine, cosine);
      sum_cosine += cosine;
      if(cosine < severe_cosine)
        ++report.number_of_severely_non_orthogonal_faces;
      const double skewness = interior_face_skewness(owner, neighbour, f, q.data(), n);
      report.max_interior_skewness = (std::max)(report.max_interior_skewness, skewness);
      if(skewness > 4)
        ++report.number_of_highly_skewed_faces;
      if(n == 4)
        report.min_face_flatness =
          (std::min)(report.min_face_flatness, f.area.length() / (fan_area(q.data(), n, f.centre) + root_very_small));
      const double small = (std::min)(volumes_[face.owner], volumes_[face.neighbour]);
      const double large = (std::max)(volumes_[face.owner], volumes_[face.neighbour]);
      report.max_neighbour_volume_ratio =
        (std::max)(report.max_neighbour_volume_ratio,
                   small > 0 ? large / small : std::numeric_limits<double>::infinity());
    }
    if(report.number_of_interior_faces > 0) {
      auto angle = [](double cosine) { return degrees_per_radian * std::acos((std::max)(-1.0, (std::min)(1.0, cosine))); };
      report.max_non_orthogonality = angle(min_cosine);
      report.average_non_orthogonality = angle(sum_cosine / double(report.number_of_interior_faces));
    }

    for(const Boundary_face_on_cell& face : adjacency_.boundary) {
      if(!status_.cell_measurable(face.cell))
        continue;
      std::array<Vector_3d, 4> q;
      const int n = face_points(face.cell, face.cell_face, q);
      const Face_centre_and_area f = face_centre_and_area(q.data(), n);
      ++report.number_of_boundary_faces;
      const double skewness = boundary_face_skewness(centres_[face.cell], f, q.data(), n);
      report.max_boundary_skewness = (std::max)(report.max_boundary_skewness, skewness);
      if(skewness > 4)
        ++report.number_of_highly_skewed_faces;
      if(n == 4)
        report.min_face_flatness =
          (std::min)(report.min_face_flatness, f.area.length() / (fan_area(q.data(), n, f.centre) + root_very_small));
    }
    report.max_skewness = (std::max)(report.max_interior_skewness, report.max_boundary_skewness);
  }

  const Mesh& mesh_;
  const Element_status& status_;
  const Face_adjacency& adjacency_;
  Cell_numbering numbering_;
  std::vector<Vector_3d> centres_;
  std::vector<double> volumes_;
};

template <class Mesh>
Quality_report compute_mesh_quality(const Mesh& mesh, const Element_status& status, const Face_adjacency& adjacency)
{
  Mesh_quality_computer<Mesh> computer(mesh, status, adjacency);
  return computer.run();
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_QUALITY_H
