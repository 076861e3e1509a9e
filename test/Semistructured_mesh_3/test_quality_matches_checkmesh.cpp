// The quality figures of check_mesh() against OpenFOAM's checkMesh on the
// same mesh (written as Gmsh 2.2, converted by gmshToFoam): cell count,
// interior faces, least and largest cell volume, largest and average
// non-orthogonality and largest skewness must agree to the 6 digits
// checkMesh prints. The box's inner vertices are jiggled so that the face
// figures are not all round numbers.
#include <CGAL/Semistructured_mesh_3/IO/write_gmsh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#include "run_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using Mesh = CGAL::Hybrid_mesh_3<>;

namespace {

using ssm3_test::run_and_capture;

// The number after `label` in the first line of `text` containing it, or NaN.
double number_after(const std::string& text, const std::string& label)
{
  const std::size_t at = text.find(label);
  if(at == std::string::npos)
    return std::numeric_limits<double>::quiet_NaN();
  return std::stod(text.substr(at + label.size()));
}

// checkMesh prints 6 significant digits.
void expect_same_figure(double ours, double openfoam, const std::string& what)
{
  EXPECT_NEAR(ours, openfoam, 1e-5 * std::max(1.0, std::abs(openfoam))) << what;
}

Mesh jiggled_box()
{
  SSM::Layered_box_options o;
  o.cells_x = 10;
  o.cells_y = 6;
  o.cells_z = 5;
  o.layers = 4;
  o.first_layer_height = 0.02;
  Mesh mesh = SSM::make_layered_box_mesh(o);
  std::vector<char> on_boundary(mesh.number_of_vertices(), 0);
  for(const auto& f : mesh.boundary_triangles())
    for(SSM::Vertex_index v : f.vertices)
      on_boundary[v] = 1;
  for(const auto& f : mesh.boundary_quadrilaterals())
    for(SSM::Vertex_index v : f.vertices)
      on_boundary[v] = 1;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for(std::size_t v = 0; v < on_boundary.size(); ++v) {
    if(on_boundary[v])
      continue;
    const Mesh::Point_3 p = mesh.point(SSM::Vertex_index(v));
    // In the layers, vertical moves well below the layer heights (0.02 and up),
    // lateral ones large enough to warp the prisms' quadrilaterals.
    const bool in_layers = p.z() < 0.15;
    const double lateral = in_layers ? 0.03 : 0.04, vertical = in_layers ? 0.004 : 0.04;
    mesh.point(SSM::Vertex_index(v)) =
      Mesh::Point_3(p.x() + lateral * unit(random), p.y() + lateral * unit(random), p.z() + vertical * unit(random));
  }
  return mesh;
}

} // namespace

TEST(QualityMatchesCheckMesh, JiggledLayeredBox)
{
  if(std::string(SSM3_GMSHTOFOAM).empty() || std::string(SSM3_CHECKMESH).empty())
    GTEST_SKIP() << "OpenFOAM (gmshToFoam, checkMesh) is not installed";
  const Mesh mesh = jiggled_box();
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  ASSERT_TRUE(report.valid());
  const SSM::Quality_report& q = report.quality;

  const std::string dir = std::string(SSM3_TEST_OUTPUT_DIR) + "/quality_vs_checkmesh";
  SSM::IO::write_gmsh(dir + ".msh", mesh, SSM::IO::Gmsh_version::v2_2);
  const std::string out = run_and_capture(std::string(SSM3_TEST_DATA_DIR) + "/../scripts/openfoam_check.sh " + dir +
                                          ".msh " + dir);
  const std::string checks = out.substr(0, out.find("#### checkMesh -allGeometry"));
  ASSERT_NE(checks.find("Mesh non-orthogonality"), std::string::npos) << out;

  EXPECT_EQ(number_after(checks, "cells:"), double(mesh.number_of_cells())) << checks;
  EXPECT_EQ(number_after(checks, "internal faces:"), double(q.number_of_interior_faces)) << checks;
  double least_volume = std::numeric_limits<double>::infinity(), largest_volume = 0;
  for(const SSM::Cell_type_quality& c : q.cell_types)
    if(c.count > 0) {
      least_volume = std::min(least_volume, c.volume.min);
      largest_volume = std::max(largest_volume, c.volume.max);
    }
  expect_same_figure(least_volume, number_after(checks, "Min volume = "), "least volume");
  expect_same_figure(largest_volume, number_after(checks, "Max volume = "), "largest volume");
  expect_same_figure(q.max_non_orthogonality, number_after(checks, "Mesh non-orthogonality Max: "),
                     "largest non-orthogonality");
  expect_same_figure(q.average_non_orthogonality, number_after(checks, "average: "), "average non-orthogonality");
  expect_same_figure(q.max_skewness, number_after(checks, "Max skewness = "), "largest skewness");
  // not round numbers: the jiggle took effect
  EXPECT_GT(q.max_non_orthogonality, 45.0);
}
