// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality report: per cell type, per face (OpenFOAM's definitions, see
// Finite_volume_geometry.h) and per boundary layer. Measurements in doubles;
// they never decide validity. The cells and faces are measured on all cores
// where TBB is, in blocks of a fixed size whose figures are merged in order,
// so the report does not depend on the number of threads.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_QUALITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_QUALITY_H

#include <CGAL/Semistructured_mesh_3/Quality_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Buffer_allocator.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Face_conformity.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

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
  // The figures of a block of cells or faces: a fixed range, merged in order.
  static constexpr std::size_t block_size = 4096;
  static std::size_t number_of_blocks(std::size_t n) { return (n + block_size - 1) / block_size; }

  struct Cell_block
  {
    Cell_type_quality quality;
    std::array<std::size_t, Quality_report::number_of_dihedral_bins> histogram{};
    std::map<int, Layer_quality> layers;
  };

  static void merge(Cell_type_quality& into, const Cell_type_quality& q)
  {
    into.count += q.count;
    for(std::size_t r = 0; r < into.count_by_region.size(); ++r)
      into.count_by_region[r] += q.count_by_region[r];
    into.volume.merge(q.volume);
    into.aspect_ratio.merge(q.aspect_ratio);
    into.dihedral_angle.merge(q.dihedral_angle);
  }

  static void merge(Layer_quality& into, const Layer_quality& q)
  {
    into.layer = q.layer;
    into.number_of_cells += q.number_of_cells;
    into.height.merge(q.height);
    into.volume.merge(q.volume);
    into.aspect_ratio.merge(q.aspect_ratio);
  }

  template <int N>
  void measure_cells(Quality_report& report, std::map<int, Layer_quality>& layers)
  {
    const auto& cells = mesh_.template cells<N>();
    std::vector<Cell_block> blocks(number_of_blocks(cells.size()));
    for_each_index(0, blocks.size(), [&](std::size_t b) {
      for(std::size_t i = b * block_size; i < (std::min)(cells.size(), (b + 1) * block_size); ++i)
        measure_cell<N>(i, blocks[b]);
    }, true, 1);
    Cell_type_quality& quality = report.of(cell_type_of(N));
    for(const Cell_block& block : blocks) {
      merge(quality, block.quality);
      for(std::size_t k = 0; k < block.histogram.size(); ++k)
        report.tetrahedron_dihedral_histogram[k] += block.histogram[k];
      for(const auto& entry : block.layers)
        merge(layers[entry.first], entry.second);
    }
  }

  template <int N>
  void measure_cell(std::size_t i, Cell_block& block)
  {
    using Faces = Cell_faces<N>;
    static const Cell_edges<N> edges;
    const auto& cells = mesh_.template cells<N>();
    const std::size_t id = numbering_.template id<N>(i);
    if(!status_.cell_measurable(id))
      return;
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
      block.quality.dihedral_angle.add(angle);
      if(N == 4) {
        const std::size_t bin =
          std::size_t(std::upper_bound(Quality_report::dihedral_bin_bounds.begin() + 1,
                                       Quality_report::dihedral_bin_bounds.end() - 1, angle) -
                      (Quality_report::dihedral_bin_bounds.begin() + 1));
        ++block.histogram[bin];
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

    ++block.quality.count;
    ++block.quality.count_by_region[std::size_t(cell.region)];
    block.quality.volume.add(cv.volume);
    block.quality.aspect_ratio.add(aspect_ratio);

    if(cell.region == Cell_region::boundary_layer) {
      Layer_quality& layer = block.layers[cell.layer];
      layer.layer = cell.layer;
      ++layer.number_of_cells;
      layer.volume.add(cv.volume);
      layer.aspect_ratio.add(aspect_ratio);
      if(N == 6)
        layer.height.add(((p[3] - p[0]).length() + (p[4] - p[1]).length() + (p[5] - p[2]).length()) / 3.0);
    }
  }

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

  // The face figures of a block of faces.
  struct Face_block
  {
    std::size_t faces = 0, severe = 0, highly_skewed = 0;
    double min_cosine = 1, sum_cosine = 0, max_skewness = 0, min_flatness = 1, max_volume_ratio = 1;

    // The figures of every face: its skewness and, for a quadrilateral, its flatness.
    void add_face(double skewness, const Face_centre_and_area& f, const Vector_3d* q, int n)
    {
      ++faces;
      max_skewness = (std::max)(max_skewness, skewness);
      if(skewness > 4)
        ++highly_skewed;
      if(n == 4)
        min_flatness = (std::min)(min_flatness, f.area.length() / (fan_area(q, n, f.centre) + root_very_small));
    }
  };

  void measure_faces(Quality_report& report)
  {
    const double severe_cosine = std::cos(70.0 / degrees_per_radian);
    const auto& interior = adjacency_.interior;
    std::vector<Face_block> blocks(number_of_blocks(interior.size()));
    for_each_index(0, blocks.size(), [&](std::size_t b) {
      Face_block& block = blocks[b];
      for(std::size_t i = b * block_size; i < (std::min)(interior.size(), (b + 1) * block_size); ++i) {
        const Interior_face& face = interior[i];
        if(!status_.cell_measurable(face.owner) || !status_.cell_measurable(face.neighbour))
          continue;
        std::array<Vector_3d, 4> q;
        const int n = face_points(face.owner, face.owner_face, q);
        const Face_centre_and_area f = face_centre_and_area(q.data(), n);
        const Vector_3d &owner = centres_[face.owner], &neighbour = centres_[face.neighbour];
        const double cosine = face_orthogonality(owner, neighbour, f.area);
        block.min_cosine = (std::min)(block.min_cosine, cosine);
        block.sum_cosine += cosine;
        if(cosine < severe_cosine)
          ++block.severe;
        block.add_face(interior_face_skewness(owner, neighbour, f, q.data(), n), f, q.data(), n);
        const double small = (std::min)(volumes_[face.owner], volumes_[face.neighbour]);
        const double large = (std::max)(volumes_[face.owner], volumes_[face.neighbour]);
        block.max_volume_ratio = (std::max)(block.max_volume_ratio,
                                            small > 0 ? large / small : std::numeric_limits<double>::infinity());
      }
    }, true, 1);
    double min_cosine = 1, sum_cosine = 0;
    for(const Face_block& block : blocks) {
      report.number_of_interior_faces += block.faces;
      min_cosine = (std::min)(min_cosine, block.min_cosine);
      sum_cosine += block.sum_cosine;
      report.number_of_severely_non_orthogonal_faces += block.severe;
      report.max_interior_skewness = (std::max)(report.max_interior_skewness, block.max_skewness);
      report.number_of_highly_skewed_faces += block.highly_skewed;
      report.min_face_flatness = (std::min)(report.min_face_flatness, block.min_flatness);
      report.max_neighbour_volume_ratio = (std::max)(report.max_neighbour_volume_ratio, block.max_volume_ratio);
    }
    if(report.number_of_interior_faces > 0) {
      auto angle = [](double cosine) { return degrees_per_radian * std::acos((std::max)(-1.0, (std::min)(1.0, cosine))); };
      report.max_non_orthogonality = angle(min_cosine);
      report.average_non_orthogonality = angle(sum_cosine / double(report.number_of_interior_faces));
    }

    const auto& boundary = adjacency_.boundary;
    blocks.assign(number_of_blocks(boundary.size()), Face_block());
    for_each_index(0, blocks.size(), [&](std::size_t b) {
      Face_block& block = blocks[b];
      for(std::size_t i = b * block_size; i < (std::min)(boundary.size(), (b + 1) * block_size); ++i) {
        const Boundary_face_on_cell& face = boundary[i];
        if(!status_.cell_measurable(face.cell))
          continue;
        std::array<Vector_3d, 4> q;
        const int n = face_points(face.cell, face.cell_face, q);
        const Face_centre_and_area f = face_centre_and_area(q.data(), n);
        block.add_face(boundary_face_skewness(centres_[face.cell], f, q.data(), n), f, q.data(), n);
      }
    }, true, 1);
    for(const Face_block& block : blocks) {
      report.number_of_boundary_faces += block.faces;
      report.max_boundary_skewness = (std::max)(report.max_boundary_skewness, block.max_skewness);
      report.number_of_highly_skewed_faces += block.highly_skewed;
      report.min_face_flatness = (std::min)(report.min_face_flatness, block.min_flatness);
    }
    report.max_skewness = (std::max)(report.max_interior_skewness, report.max_boundary_skewness);
  }

  const Mesh& mesh_;
  const Element_status& status_;
  const Face_adjacency& adjacency_;
  Cell_numbering numbering_;
  Buffer<Vector_3d> centres_;
  Buffer<double> volumes_;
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
