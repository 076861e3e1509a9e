// Tests of the geometry gallery: every case, at its defaults and at parameter
// extremes, is a closed, manifold, outward-oriented surface without
// self-intersections or degenerate triangles, with exactly the documented
// patches; its enclosed volume matches the analytic volume within the
// tessellation error; its vertices lie on the analytic geometry; its sharp
// features are found by PMP::detect_sharp_edges. Bad specifications raise
// Input_error naming the fault.
#include <CGAL/Semistructured_mesh_3/IO/write_tagged_stl.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <sys/wait.h>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = SSM::Tagged_surface_mesh<K>;
using Mesh = Surface::Mesh;
using Point = K::Point_3;

namespace {

const double pi = CGAL_PI;

const SSM::Gallery_case& find_case(const std::string& name)
{
  for(const auto& c : SSM::gallery_cases())
    if(c.name == name)
      return c;
  throw std::runtime_error("no case " + name);
}

// What a case must satisfy besides the common checks.
struct Expected
{
  std::vector<std::string> patch_names;
  double volume = 0;           // of the analytic domain
  double volume_tolerance = 0; // the tessellation error bound (derived for each case)
  // Patch pairs whose every common edge must be sharp (normals more than 60 degrees apart).
  std::vector<std::pair<std::string, std::string>> sharp_between;
  // For patches with sharp lines inside them (a sharp trailing edge inside a
  // blade patch, ...): the number of connected sharp polylines; other patches: none.
  std::map<std::string, int> sharp_lines_inside;
  // Residual of "vertex lies on the analytic surface of its patch", per patch
  // (a vertex shared by patches must satisfy each of them).
  std::map<std::string, std::function<double(const Point&)>> on_surface;
  double on_surface_tolerance = 1e-12;
};

const double sharp_angle = 60;

int patch_of(const Surface& s, const std::string& name)
{
  const int id = s.find_patch(name);
  EXPECT_GE(id, 0) << "no patch " << name;
  return id;
}

// Connected components of the sharp edges whose two faces are in patch `patch`.
int sharp_lines_inside(const Mesh& mesh, const Surface& s, int patch,
                       const Mesh::Property_map<Mesh::Edge_index, bool>& sharp)
{
  std::map<Mesh::Vertex_index, Mesh::Vertex_index> parent;
  std::function<Mesh::Vertex_index(Mesh::Vertex_index)> root = [&](Mesh::Vertex_index v) {
    while(parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for(auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    if(!get(sharp, e) || s.patch(face(h, mesh)) != patch || s.patch(face(opposite(h, mesh), mesh)) != patch)
      continue;
    for(auto v : {source(h, mesh), target(h, mesh)})
      if(!parent.count(v))
        parent[v] = v;
    parent[root(source(h, mesh))] = root(target(h, mesh));
  }
  std::set<Mesh::Vertex_index> roots;
  for(auto& [v, p] : parent)
    roots.insert(root(v));
  return int(roots.size());
}

void check_surface(const std::string& spec, const Expected& expected)
{
  SCOPED_TRACE(spec);
  const Surface s = SSM::make_gallery_surface(spec);
  const Mesh& mesh = s.mesh();
  ASSERT_GT(mesh.number_of_faces(), 0u);

  // Topology: closed, valid, 2-manifold.
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::is_closed(mesh));
  // A vertex is manifold if one circulation around it meets all the
  // halfedges pointing to it (one umbrella).
  std::vector<std::size_t> incoming(mesh.number_of_vertices(), 0);
  for(auto h : halfedges(mesh))
    ++incoming[target(h, mesh)];
  std::size_t non_manifold = 0;
  for(auto v : vertices(mesh)) {
    std::size_t around = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh)) {
      (void)h;
      ++around;
    }
    non_manifold += around == incoming[v] ? 0 : 1;
  }
  EXPECT_EQ(non_manifold, 0u);

  // Geometry, by exact predicates: no degenerate triangle, no self-intersection, outward.
  std::size_t degenerate = 0;
  for(auto f : faces(mesh))
    degenerate += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
  EXPECT_EQ(degenerate, 0u);
  EXPECT_FALSE(PMP::does_self_intersect(mesh));
  EXPECT_TRUE(PMP::is_outward_oriented(mesh));

  // Patches: exactly the documented names, each used; the viscous ones among them.
  EXPECT_EQ(s.patch_names(), expected.patch_names);
  std::vector<std::size_t> faces_per_patch(s.number_of_patches(), 0);
  for(auto f : faces(mesh)) {
    const int p = s.patch(f);
    ASSERT_TRUE(p >= 0 && p < int(s.number_of_patches()));
    ++faces_per_patch[p];
  }
  for(std::size_t p = 0; p < faces_per_patch.size(); ++p)
    EXPECT_GT(faces_per_patch[p], 0u) << "patch " << s.patch_names()[p] << " is empty";
  std::string name = spec.substr(0, spec.find('?'));
  if(name.rfind("gallery:", 0) == 0)
    name = name.substr(8);
  for(const std::string& viscous : find_case(name).viscous_patches)
    EXPECT_GE(s.find_patch(viscous), 0) << "viscous patch " << viscous << " missing";

  // Volume. PMP::volume is positive for an outward-oriented surface.
  const double volume = CGAL::to_double(PMP::volume(mesh));
  EXPECT_NEAR(volume, expected.volume, expected.volume_tolerance)
    << "analytic " << expected.volume << ", tolerance " << expected.volume_tolerance;

  // Vertices on the analytic geometry.
  for(const auto& [patch_name, residual] : expected.on_surface) {
    const int patch = patch_of(s, patch_name);
    double worst = 0;
    for(auto f : faces(mesh)) {
      if(s.patch(f) != patch)
        continue;
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
        worst = std::max(worst, std::abs(residual(mesh.point(v))));
    }
    EXPECT_LE(worst, expected.on_surface_tolerance) << "vertices off the surface of patch " << patch_name;
  }

  // Sharp features.
  Mesh copy = mesh; // detect_sharp_edges adds a property map
  auto sharp = copy.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(copy, sharp_angle, sharp);
  for(const auto& [first, second] : expected.sharp_between) {
    const int a = patch_of(s, first), b = patch_of(s, second);
    std::size_t common = 0, found = 0;
    for(auto e : edges(copy)) {
      const auto h = halfedge(e, copy);
      const int pa = s.patch(face(h, copy)), pb = s.patch(face(opposite(h, copy), copy));
      if((pa == a && pb == b) || (pa == b && pb == a)) {
        ++common;
        found += get(sharp, e) ? 1 : 0;
      }
    }
    EXPECT_GT(common, 0u) << first << " and " << second << " do not meet";
    EXPECT_EQ(found, common) << "edges between " << first << " and " << second << " not all sharp";
  }
  for(std::size_t p = 0; p < s.number_of_patches(); ++p) {
    const auto inside = expected.sharp_lines_inside.find(s.patch_names()[p]);
    const int lines = inside == expected.sharp_lines_inside.end() ? 0 : inside->second;
    EXPECT_EQ(sharp_lines_inside(copy, s, int(p), sharp), lines) << "sharp lines inside patch " << s.patch_names()[p];
  }
}

// Tessellation error of the enclosed volume. A triangle whose vertices lie on
// a smooth surface with normal curvatures at most kappa deviates from it by
// at most (M/2) rho^2, where rho is the radius of the triangle's smallest
// enclosing circle and M bounds the second derivatives of the surface seen
// as a graph over the triangle's plane (the error bound of linear
// interpolation); M <= kappa / cos^3(theta), theta the largest angle between
// the surface normal over the triangle and the triangle's normal, at most
// kappa * (longest edge). The volume between the triangle and the surface is
// at most its area times that deviation. `curvature` gives kappa per curved
// patch; planar patches have none.
double tessellation_bound(const Surface& s, const std::map<std::string, double>& curvature)
{
  const Mesh& mesh = s.mesh();
  double bound = 0;
  for(auto f : faces(mesh)) {
    const auto found = curvature.find(s.patch_names()[s.patch(f)]);
    if(found == curvature.end())
      continue;
    const double kappa = found->second;
    const auto h = halfedge(f, mesh);
    const Point a = mesh.point(source(h, mesh)), b = mesh.point(target(h, mesh)),
                c = mesh.point(target(next(h, mesh), mesh));
    const double ab = std::sqrt(CGAL::squared_distance(a, b)), bc = std::sqrt(CGAL::squared_distance(b, c)),
                 ca = std::sqrt(CGAL::squared_distance(c, a));
    const double longest = std::max({ab, bc, ca});
    const double area = std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
    const bool obtuse = CGAL::angle(a, b, c) == CGAL::OBTUSE || CGAL::angle(b, c, a) == CGAL::OBTUSE ||
                        CGAL::angle(c, a, b) == CGAL::OBTUSE;
    const double rho = obtuse ? longest / 2 : ab * bc * ca / (4 * area);
    const double theta = std::min(kappa * longest, 1.0);
    bound += area * kappa * rho * rho / (2 * std::pow(std::cos(theta), 3));
  }
  return bound;
}

// The box patches of box_cylinder-like cases: every pair of box faces that
// meet along a box edge.
std::vector<std::pair<std::string, std::string>> box_edges(const std::string& floor, const std::string& ceiling,
                                                           const std::string& inlet, const std::string& outlet,
                                                           const std::string& low_y, const std::string& high_y)
{
  std::vector<std::pair<std::string, std::string>> pairs;
  for(const std::string& z : {floor, ceiling})
    for(const std::string& other : {inlet, outlet, low_y, high_y})
      pairs.emplace_back(z, other);
  for(const std::string& x : {inlet, outlet})
    for(const std::string& y : {low_y, high_y})
      pairs.emplace_back(x, y);
  return pairs;
}

// box_cylinder and leaned_cylinder. Horizontal sections of the wall are
// polygons inscribed in the section ellipse (semi-axes r / sin a and r) with
// vertices at equal steps of the angle around the axis: an affine image of a
// regular polygon inscribed in the circle, so the tessellated hole has volume
// (H / sin a) (n/2) r^2 sin(2 pi / n) exactly (half: the half polygon,
// (H / sin a) (m/2) r^2 sin(pi / m)), and the tessellation error is the
// difference to the exact (H / sin a) pi r^2 (resp. half of it).
Expected box_cylinder_expected(double angle, double radius, double length, double width, double height, bool half,
                               int resolution)
{
  Expected e;
  const double a = angle * pi / 180, sin_a = angle == 90 ? 1 : std::sin(a), cos_a = angle == 90 ? 0 : std::cos(a);
  const double box = length * (half ? width / 2 : width) * height;
  const double exact_hole = (half ? 0.5 : 1) * pi * radius * radius * height / sin_a;
  const int m = half ? (resolution + 1) / 2 : resolution;
  const double polygon_hole = (half ? m / 2. * std::sin(pi / m) : m / 2. * std::sin(2 * pi / m)) * radius * radius *
                              height / sin_a;
  e.volume = box - exact_hole;
  e.volume_tolerance = (exact_hole - polygon_hole) + 1e-10 * box;
  e.patch_names = {"floor", "ceiling", "inlet", "outlet", half ? "symmetry" : "side_left", "side_right", "cylinder"};
  e.sharp_between =
    box_edges("floor", "ceiling", "inlet", "outlet", half ? "symmetry" : "side_left", "side_right");
  if(angle == 90) {
    e.sharp_between.emplace_back("floor", "cylinder");
    e.sharp_between.emplace_back("ceiling", "cylinder");
  }
  if(half)
    e.sharp_between.emplace_back("symmetry", "cylinder");
  // The axis meets the floor at (5r + r / sin a, width / 2, 0), direction (cos a, 0, sin a).
  const double xc = 5 * radius + radius / sin_a, yc = width / 2;
  e.on_surface["cylinder"] = [=](const Point& p) {
    const double dx = p.x() - xc, dy = p.y() - yc, dz = p.z();
    const double along = dx * cos_a + dz * sin_a;
    return std::sqrt(std::max(0., dx * dx + dy * dy + dz * dz - along * along)) - radius;
  };
  e.on_surface["floor"] = [](const Point& p) { return p.z(); };
  e.on_surface["ceiling"] = [=](const Point& p) { return p.z() - height; };
  e.on_surface["inlet"] = [](const Point& p) { return p.x(); };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - length; };
  e.on_surface[half ? "symmetry" : "side_left"] = [=](const Point& p) { return p.y() - (half ? width / 2 : 0); };
  e.on_surface["side_right"] = [=](const Point& p) { return p.y() - width; };
  return e;
}

double leaned_length(double angle, double radius, double height)
{
  // 2.5 diameters upstream, the two footprints' half-lengths r / sin a, the
  // lean's shift H / tan a, 4.5 diameters downstream
  const double a = angle * pi / 180;
  return angle == 90 ? 16 * radius : 14 * radius + 2 * radius / std::sin(a) + height / std::tan(a);
}

} // namespace

TEST(Gallery, CasesAreDocumented)
{
  std::set<std::string> names;
  for(const auto& c : SSM::gallery_cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << "case " << c.name << " listed twice";
    EXPECT_FALSE(c.description.empty()) << c.name;
    EXPECT_FALSE(c.viscous_patches.empty()) << c.name;
    for(const auto& v : c.viscous_patches)
      EXPECT_NE(std::find(c.patch_names.begin(), c.patch_names.end(), v), c.patch_names.end())
        << c.name << ": viscous patch " << v << " is not one of its patches";
    bool has_resolution = false;
    for(const auto& p : c.parameters) {
      EXPECT_LE(p.min_value, p.default_value) << c.name << "." << p.name;
      EXPECT_LE(p.default_value, p.max_value) << c.name << "." << p.name;
      EXPECT_FALSE(p.description.empty()) << c.name << "." << p.name;
      has_resolution = has_resolution || p.name == "resolution";
    }
    EXPECT_TRUE(has_resolution) << c.name;
    // The documented patch names are those of the default surface.
    EXPECT_EQ(SSM::make_gallery_surface(c.name).patch_names(), c.patch_names) << c.name;
  }
}

TEST(Gallery, BoxCylinderUpright)
{
  check_surface("box_cylinder", box_cylinder_expected(90, 0.25, 4, 2, 1, false, 192));
  check_surface("gallery:box_cylinder?half=1", box_cylinder_expected(90, 0.25, 4, 2, 1, true, 192));
  check_surface("box_cylinder?resolution=24&radius=0.9", box_cylinder_expected(90, 0.9, 14.4, 2, 1, false, 24));
}

TEST(Gallery, BoxCylinderLeaned)
{
  for(double angle : {45., 20., 10.})
    for(bool half : {false, true}) {
      const std::string spec =
        "box_cylinder?angle=" + std::to_string(int(angle)) + "&half=" + std::to_string(int(half));
      check_surface(spec, box_cylinder_expected(angle, 0.25, leaned_length(angle, 0.25, 1), 2, 1, half, 192));
    }
  check_surface("leaned_cylinder", box_cylinder_expected(45, 0.25, leaned_length(45, 0.25, 1), 2, 1, true, 192));
  check_surface("leaned_cylinder?angle=10&length=12&height=0.5",
                box_cylinder_expected(10, 0.25, 12, 2, 0.5, true, 192));
}

TEST(Gallery, FlatPlate)
{
  auto expected = [](double plate, double upstream, double height, double thickness) {
    Expected e;
    e.patch_names = {"back", "front", "inlet", "outlet", "symmetry", "plate", "farfield"};
    e.volume = (plate + upstream) * height * thickness; // planar faces only: no tessellation error
    e.volume_tolerance = 1e-10 * e.volume;
    for(const char* side : {"back", "front"})
      for(const char* other : {"inlet", "outlet", "symmetry", "plate", "farfield"})
        e.sharp_between.emplace_back(side, other);
    e.sharp_between.insert(e.sharp_between.end(),
                           {{"inlet", "symmetry"}, {"inlet", "farfield"}, {"outlet", "plate"}, {"outlet", "farfield"}});
    e.on_surface["back"] = [](const Point& p) { return p.z(); };
    e.on_surface["front"] = [=](const Point& p) { return p.z() - thickness; };
    e.on_surface["symmetry"] = [](const Point& p) { return p.y() + std::max(0., p.x()); }; // y = 0 and x <= 0
    e.on_surface["plate"] = [](const Point& p) { return p.y() + std::max(0., -p.x()); };   // y = 0 and x >= 0
    e.on_surface["farfield"] = [=](const Point& p) { return p.y() - height; };
    e.on_surface["inlet"] = [=](const Point& p) { return p.x() + upstream; };
    e.on_surface["outlet"] = [=](const Point& p) { return p.x() - plate; };
    return e;
  };
  check_surface("flat_plate", expected(1, 0.5, 0.5, 0.05));
  check_surface("flat_plate?resolution=4&thickness=2&upstream=0.01", expected(1, 0.01, 0.5, 2));
}

TEST(Gallery, CylinderSlab)
{
  auto expected = [](double radius, double upstream, double downstream, double half_height, double thickness,
                     int resolution) {
    Expected e;
    e.patch_names = {"back", "front", "inlet", "outlet", "farfield", "cylinder"};
    // the hole is a prism on the regular polygon inscribed in the circle
    const double exact_hole = pi * radius * radius * thickness;
    const double polygon_hole = resolution / 2. * std::sin(2 * pi / resolution) * radius * radius * thickness;
    const double box = (upstream + downstream) * 2 * half_height * thickness;
    e.volume = box - exact_hole;
    e.volume_tolerance = exact_hole - polygon_hole + 1e-10 * box;
    e.sharp_between = box_edges("back", "front", "inlet", "outlet", "farfield", "farfield");
    e.sharp_between.insert(e.sharp_between.end(), {{"back", "cylinder"}, {"front", "cylinder"}});
    e.on_surface["cylinder"] = [=](const Point& p) { return std::hypot(p.x(), p.y()) - radius; };
    e.on_surface["back"] = [](const Point& p) { return p.z(); };
    e.on_surface["front"] = [=](const Point& p) { return p.z() - thickness; };
    e.on_surface["farfield"] = [=](const Point& p) { return std::abs(p.y()) - half_height; };
    return e;
  };
  check_surface("cylinder_slab", expected(0.5, 5, 15, 5, 0.5, 192));
  check_surface("cylinder_slab?radius=1&upstream=1.2&downstream=1.2&half_height=1.2&resolution=24&thickness=0.001",
                expected(1, 1.2, 1.2, 1.2, 0.001, 24));
}

// annular_cascade: the sector between the cylinders minus the blade. The
// blade spans the angle (A / r_mid) at every radius (A the area of its
// section in the developed plane at mid span), so its volume is
// (A / r_mid) (r_c^2 - r_h^2) / 2. A biconvex section is two circular
// segments: A = R^2 (alpha - sin alpha), alpha = 2 asin(c / 2R).
// Curvature of the blade X(s, r) = (x(s), r cos phi(s), r sin phi(s)),
// phi = y / r_mid, s the arc length of the section (curvature k) at mid
// span: with rho = r / r_mid, E = x'^2 + rho^2 y'^2 >= min(1, rho)^2, F = 0,
// G = 1, L = rho k / sqrt(E), M = x' y' / (r_mid sqrt(E)), N = 0, so the
// principal curvatures are at most |L| / E + |M| / sqrt(E)
// <= rho k / E^1.5 + 1 / (2 r_mid E).
struct Cascade
{
  int blades = 24;
  double hub = 0.8, casing = 1, chord = 0.25, thickness = 0.1, stagger = 0, upstream = 0.4, downstream = 0.6;
};

Expected annular_cascade_expected(const Cascade& c, const Surface& s)
{
  Expected e;
  e.patch_names = {"blade", "hub", "casing", "inlet", "outlet", "periodic_lower", "periodic_upper"};
  const double pitch = 2 * pi / c.blades, r_mid = (c.hub + c.casing) / 2, t = c.thickness * c.chord;
  const double R = (c.chord * c.chord / 4 + t * t / 4) / t, alpha = 2 * std::asin(c.chord / (2 * R));
  const double section_area = R * R * (alpha - std::sin(alpha));
  e.volume = (c.casing * c.casing - c.hub * c.hub) / 2 * (pitch * (c.upstream + c.downstream) - section_area / r_mid);
  const double rho_min = c.hub / r_mid, rho_max = c.casing / r_mid, E = std::pow(std::min(1., rho_min), 2);
  const double blade_curvature = rho_max / R / std::pow(E, 1.5) + 1 / (2 * r_mid * E);
  e.volume_tolerance =
    tessellation_bound(s, {{"hub", 1 / c.hub}, {"casing", 1 / c.casing}, {"blade", blade_curvature}}) +
    1e-10 * e.volume;
  for(const char* wall : {"hub", "casing"})
    for(const char* other : {"inlet", "outlet", "periodic_lower", "periodic_upper", "blade"})
      e.sharp_between.emplace_back(wall, other);
  for(const char* end : {"inlet", "outlet"})
    for(const char* side : {"periodic_lower", "periodic_upper"})
      e.sharp_between.emplace_back(end, side);
  e.sharp_lines_inside["blade"] = 2; // leading and trailing edges
  e.on_surface["hub"] = [=](const Point& p) { return std::hypot(p.y(), p.z()) - c.hub; };
  e.on_surface["casing"] = [=](const Point& p) { return std::hypot(p.y(), p.z()) - c.casing; };
  e.on_surface["inlet"] = [=](const Point& p) { return p.x() + c.upstream; };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - c.downstream; };
  e.on_surface["periodic_lower"] = [=](const Point& p) {
    return p.y() * std::sin(-pitch / 2) - p.z() * std::cos(-pitch / 2);
  };
  e.on_surface["periodic_upper"] = [=](const Point& p) {
    return p.y() * std::sin(pitch / 2) - p.z() * std::cos(pitch / 2);
  };
  // On the blade: the developed point (x, r_mid phi), un-staggered, lies on
  // one of the arcs, centred at (0, -+(R - t/2)) from the mid chord.
  const double g = c.stagger * pi / 180;
  e.on_surface["blade"] = [=](const Point& p) {
    const double y = r_mid * std::atan2(p.z(), p.y());
    const double xi = std::cos(g) * p.x() + std::sin(g) * y, eta = -std::sin(g) * p.x() + std::cos(g) * y;
    const double centre = eta >= 0 ? -(R - t / 2) : R - t / 2;
    return std::hypot(xi, eta - centre) - R;
  };
  e.on_surface_tolerance = 1e-12;
  return e;
}

TEST(Gallery, AnnularCascade)
{
  for(const std::string& parameters : {std::string(""), std::string("?stagger=40&blades=12&resolution=16"),
                                       std::string("?stagger=-60&blades=6&thickness=0.3&hub_radius=0.3")}) {
    Cascade c;
    if(parameters.find("stagger=40") != std::string::npos)
      c.stagger = 40, c.blades = 12;
    if(parameters.find("stagger=-60") != std::string::npos)
      c.stagger = -60, c.blades = 6, c.thickness = 0.3, c.hub = 0.3;
    const std::string spec = "annular_cascade" + parameters;
    check_surface(spec, annular_cascade_expected(c, SSM::make_gallery_surface(spec)));
  }
}

// Gauss-Legendre (8 points) on n equal panels of [a, b]: the quadrature for
// the analytic areas and volumes of smooth integrands (error far below the
// tessellation bounds).
double integrate(const std::function<double(double)>& f, double a, double b, int n = 400)
{
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double sum = 0;
  for(int i = 0; i < n; ++i) {
    const double lo = a + (b - a) * i / n, hi = a + (b - a) * (i + 1) / n, mid = (lo + hi) / 2, half = (hi - lo) / 2;
    for(int k = 0; k < 4; ++k)
      sum += half * w[k] * (f(mid - half * x[k]) + f(mid + half * x[k]));
  }
  return sum;
}

// Largest curvature of a closed section sampled densely from its exact
// parametric form (the circle through three consecutive samples).
double largest_curvature(const SSM::internal::gallery::Section& s)
{
  double largest = 0;
  for(std::size_t i = 0; i < s.size(); ++i) {
    const auto &a = s[(i + s.size() - 1) % s.size()], &b = s[i], &c = s[(i + 1) % s.size()];
    const double ab = std::hypot(b.x - a.x, b.y - a.y), bc = std::hypot(c.x - b.x, c.y - b.y),
                 ca = std::hypot(a.x - c.x, a.y - c.y);
    const double cross = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    largest = std::max(largest, 2 * cross / (ab * bc * ca));
  }
  return largest;
}

// turbine_vane: span x (pitch x axial length - vane section area). The
// passage between the two periodic lines, one pitch apart in y and graphs
// over x, has area pitch x length. The section is the NACA half-thickness
// t(xi) laid along the normals of the camber arc C(beta), xi = 1/2 + R sin beta:
// the map (xi, n) -> C + n N has Jacobian |C'(xi)| - n k, k the camber
// curvature, so the area is chord^2 int 2 t(xi) |C'(xi)| dxi with
// |C'(xi)| = 1 / cos beta (integrated in u = sqrt(xi), smooth).
struct Vane
{
  double chord = 1, camber = 70, thickness = 0.2, pitch = 0.8, span = 1, upstream = 0.5, downstream = 1;
  int resolution = 64;
};

Expected turbine_vane_expected(const Vane& v, const Surface& s)
{
  namespace G = SSM::internal::gallery;
  Expected e;
  e.patch_names = {"vane", "hub", "shroud", "inlet", "outlet", "periodic_lower", "periodic_upper"};
  const double theta = v.camber * pi / 180, R = 0.5 / std::sin(theta / 2), stagger = -theta / 2;
  const double area = v.chord * v.chord * integrate([&](double u) {
                        const double xi = u * u, beta = std::asin((xi - 0.5) / R);
                        return 2 * G::naca_half_thickness(xi, v.thickness) / std::cos(beta) * 2 * u;
                      }, 0, 1);
  // axial extent: from the leading edge's foremost point to the trailing edge
  const G::Section dense = G::rotated_section(G::cambered_section(v.chord, v.thickness, theta, 100000), stagger, 0, 0, 0, 0);
  double x_lead = 0;
  for(const auto& q : dense)
    x_lead = std::min(x_lead, q.x);
  const double te_x = v.chord * std::cos(stagger), te_y = v.chord * std::sin(stagger);
  const double x_in = x_lead - v.upstream, x_out = te_x + v.downstream;
  e.volume = v.span * (v.pitch * (x_out - x_in) - area);
  e.volume_tolerance = tessellation_bound(s, {{"vane", largest_curvature(dense)},
                                              {"periodic_lower", 1 / (R * v.chord)},
                                              {"periodic_upper", 1 / (R * v.chord)}}) +
                       1e-10 * e.volume;
  for(const char* wall : {"hub", "shroud"})
    for(const char* other : {"inlet", "outlet", "periodic_lower", "periodic_upper", "vane"})
      e.sharp_between.emplace_back(wall, other);
  // Upstream the periodic surfaces are axial: square to the inlet. At the
  // outlet they lean by the exit angle (= camber): the normals of the upper
  // one and the outlet are 90 - camber apart, of the lower one 90 + camber.
  e.sharp_between.insert(e.sharp_between.end(),
                         {{"inlet", "periodic_lower"}, {"inlet", "periodic_upper"}, {"outlet", "periodic_lower"}});
  if(90 - v.camber > sharp_angle)
    e.sharp_between.emplace_back("outlet", "periodic_upper");
  e.sharp_lines_inside["vane"] = 1; // the trailing edge; the leading edge is round
  e.on_surface["hub"] = [](const Point& p) { return p.z(); };
  e.on_surface["shroud"] = [=](const Point& p) { return p.z() - v.span; };
  e.on_surface["inlet"] = [=](const Point& p) { return p.x() - x_in; };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - x_out; };
  // The mid-passage line: y = 0 up to the leading edge, the camber arc
  // (centre rotated by the stagger), the exit line from the trailing edge.
  const double cx = std::cos(stagger) * 0.5 * v.chord - std::sin(stagger) * (-R * std::cos(theta / 2)) * v.chord;
  const double cy = std::sin(stagger) * 0.5 * v.chord + std::cos(stagger) * (-R * std::cos(theta / 2)) * v.chord;
  auto mid_passage = [=](double x, double y) {
    if(x <= 1e-12)
      return std::abs(y);
    if(x <= te_x + 1e-12)
      return std::abs(std::hypot(x - cx, y - cy) - R * v.chord);
    return std::abs((x - te_x) * std::sin(theta) + (y - te_y) * std::cos(theta)); // distance to the exit line
  };
  e.on_surface["periodic_lower"] = [=](const Point& p) { return mid_passage(p.x(), p.y() + v.pitch / 2); };
  e.on_surface["periodic_upper"] = [=](const Point& p) { return mid_passage(p.x(), p.y() - v.pitch / 2); };
  e.on_surface_tolerance = 1e-12;
  return e;
}

TEST(Gallery, TurbineVane)
{
  check_surface("turbine_vane", turbine_vane_expected(Vane(), SSM::make_gallery_surface("turbine_vane")));
  Vane v;
  v.camber = 85, v.thickness = 0.1, v.pitch = 1.5, v.span = 0.05, v.resolution = 8;
  const std::string spec = "turbine_vane?camber=85&thickness=0.1&pitch=1.5&span=0.05&resolution=8";
  check_surface(spec, turbine_vane_expected(v, SSM::make_gallery_surface(spec)));
  Vane w;
  w.camber = 5, w.thickness = 0.3, w.chord = 2, w.pitch = 2;
  const std::string thick = "turbine_vane?camber=5&thickness=0.3&chord=2&pitch=2";
  check_surface("turbine_vane?thickness=0.04&resolution=16", turbine_vane_expected([] { Vane t; t.thickness = 0.04; t.resolution = 16; return t; }(), SSM::make_gallery_surface("turbine_vane?thickness=0.04&resolution=16")));
  check_surface(thick, turbine_vane_expected(w, SSM::make_gallery_surface(thick)));
}

// half_nacelle: the half box minus half the wall ring and half the
// spheroid. By Pappus the ring swept by the wall section (area A, centroid on
// the chord line at the mean radius R) has volume 2 pi R A; the closed NACA
// section has A = 2 c^2 int t(xi) dxi, a polynomial in sqrt(xi):
// A = 10 T c^2 (0.2969 2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5).
// Curvatures: wall, the section's largest curvature or the circumferential
// 1 / r at the smallest radius; spheroid (semi-axes a > b), a / b^2 at the poles.
struct Nacelle
{
  double length = 1, radius = 0.5, thickness = 0.15, body_radius = 0.2, body_length = 1, body_center = 0.9;
  double farfield = 2, upstream = 2, downstream = 3;
  int resolution = 128;
};

double naca_area(double chord, double thickness)
{
  return 10 * thickness * chord * chord * (0.2969 * 2 / 3 - 0.1260 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
}

Expected half_nacelle_expected(const Nacelle& n, const Surface& s)
{
  namespace G = SSM::internal::gallery;
  Expected e;
  e.patch_names = {"nacelle", "centerbody", "inlet", "outlet", "symmetry", "farfield"};
  const double a = n.body_length / 2, b = n.body_radius;
  const double x_in = std::min(0., n.body_center - a) - n.upstream;
  const double x_out = std::max(n.length, n.body_center + a) + n.downstream;
  const double box = (x_out - x_in) * n.farfield * 2 * n.farfield;
  e.volume = box - pi * n.radius * naca_area(n.length, n.thickness) - 2. / 3 * pi * a * b * b;
  G::Section dense = G::naca_section(n.length, n.thickness, 100000);
  const double wall_curvature =
    std::max(largest_curvature(dense), 1 / (n.radius - 0.51 * n.thickness * n.length));
  const double body_curvature = std::max(a / (b * b), 1 / b) * (a >= b ? 1 : b * b / (a * a));
  e.volume_tolerance = tessellation_bound(s, {{"nacelle", wall_curvature}, {"centerbody", body_curvature}}) +
                       1e-10 * box;
  e.sharp_between = {{"symmetry", "inlet"},  {"symmetry", "outlet"},  {"symmetry", "farfield"},
                     {"inlet", "farfield"},  {"outlet", "farfield"},  {"symmetry", "nacelle"},
                     {"symmetry", "centerbody"}};
  e.sharp_lines_inside["nacelle"] = 1;  // the trailing edge, half a circle
  e.sharp_lines_inside["farfield"] = 2; // the box edges y = farfield, z = -+farfield
  e.on_surface["symmetry"] = [](const Point& p) { return p.y(); };
  e.on_surface["inlet"] = [=](const Point& p) { return p.x() - x_in; };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - x_out; };
  e.on_surface["farfield"] = [=](const Point& p) {
    return std::min({std::abs(p.y() - n.farfield), std::abs(p.z() - n.farfield), std::abs(p.z() + n.farfield)});
  };
  e.on_surface["centerbody"] = [=](const Point& p) {
    const double u = (p.x() - n.body_center) / a, v = std::hypot(p.y(), p.z()) / b;
    return (u * u + v * v - 1) * std::min(a, b);
  };
  e.on_surface_tolerance = 1e-12;
  return e;
}

TEST(Gallery, HalfNacelle)
{
  check_surface("half_nacelle", half_nacelle_expected(Nacelle(), SSM::make_gallery_surface("half_nacelle")));
  Nacelle n;
  n.thickness = 0.3, n.body_radius = 0.05, n.body_length = 0.3, n.body_center = 0.5, n.resolution = 16;
  n.farfield = 0.8, n.upstream = 0.05, n.downstream = 0.05;
  const std::string spec = "half_nacelle?thickness=0.3&centerbody_radius=0.05&centerbody_length=0.3&"
                           "centerbody_center=0.5&resolution=16&farfield=0.8&upstream=0.05&downstream=0.05";
  check_surface(spec, half_nacelle_expected(n, SSM::make_gallery_surface(spec)));
}

// transition_duct: the section at x = t L is c = (1 - b) c0 + b c1,
// b = 3t^2 - 2t^3, so its area is (1-b)^2 A0 + b^2 A1 + 2 b (1-b) A01 with
// the mixed area A01 = 1/4 closed-int (y0 dz1 - z0 dy1 + y1 dz0 - z1 dy0), and
// V = L int A dt = L (13 (A0 + A1) + 9 A01) / 35 (int (1-b)^2 = int b^2 = 13/35,
// int b (1-b) = 9/70).
// Tessellation: the wall is a structured grid of the map S(s, t) = (t L, c(s,t))
// over steps ds = 1/n_k, dt (at most the largest station step); a flat triangle is the linear interpolant
// of S over a right triangle of the parameter plane, off S by at most
// (M2 / 2) rho^2, rho = sqrt(ds^2 + dt^2) / 2, M2 bounding |S_dd| for unit
// directions d: M2 <= the largest eigenvalue of [[|S_ss|, |S_st|], [|S_st|, |S_tt|]]
// with |S_ss| <= max(|c0''|, |c1''|), |S_st| <= 1.5 (|c0'| + |c1'|) (|b'| <= 1.5),
// |S_tt| <= 6 max|c1 - c0| (|b''| <= 6).
Expected transition_duct_expected(const SSM::internal::gallery::Transition_duct_shape& d, int resolution,
                                  const Surface& s)
{
  Expected e;
  e.patch_names = {"inlet", "outlet", "wall_outer", "wall_inner", "wall_sides"};
  const double A0 = pi * d.inlet_radius * d.inlet_radius;
  const double r_in = d.exit_radius - d.exit_height / 2, r_out = d.exit_radius + d.exit_height / 2;
  const double A1 = d.exit_angle / 2 * (r_out * r_out - r_in * r_in);
  double A01 = 0;
  const double step = 1e-6;
  for(int k = 0; k < 4; ++k)
    A01 += 0.25 * integrate([&](double u) {
      const auto c0 = d.inlet(k, u), c1 = d.exit(k, u);
      const auto c0a = d.inlet(k, u - step), c0b = d.inlet(k, u + step);
      const auto c1a = d.exit(k, u - step), c1b = d.exit(k, u + step);
      const double dy0 = (c0b.x - c0a.x) / (2 * step), dz0 = (c0b.y - c0a.y) / (2 * step);
      const double dy1 = (c1b.x - c1a.x) / (2 * step), dz1 = (c1b.y - c1a.y) / (2 * step);
      return c0.x * dz1 - c0.y * dy1 + c1.x * dz0 - c1.y * dy0;
    }, step, 1 - step, 100);
  e.volume = d.length * (13 * (A0 + A1) + 9 * A01) / 35;

  const double h = d.spacing(resolution);
  const int stations = d.stations(resolution);
  std::map<std::string, double> wall_area, deviation;
  const Mesh& mesh = s.mesh();
  for(auto f : faces(mesh))
    wall_area[s.patch_names()[s.patch(f)]] += std::sqrt(CGAL::to_double(PMP::face_area(f, mesh)) *
                                                        CGAL::to_double(PMP::face_area(f, mesh)));
  const char* patch_of_piece[4] = {"wall_outer", "wall_sides", "wall_inner", "wall_sides"};
  for(int k = 0; k < 4; ++k) {
    const double turn = d.circle_end(k) - d.circle_angle(k);
    const double c0_first = d.inlet_radius * turn, c0_second = d.inlet_radius * turn * turn;
    double c1_first, c1_second, farthest;
    if(k == 0 || k == 2) {
      const double r = k == 0 ? r_out : r_in;
      c1_first = r * d.exit_angle, c1_second = r * d.exit_angle * d.exit_angle;
      farthest = std::abs(d.axis_z()) + r;
    } else {
      const auto a = d.corner(k), b = d.corner((k + 1) % 4);
      c1_first = std::hypot(b.x - a.x, b.y - a.y), c1_second = 0;
      farthest = std::max(std::hypot(a.x, a.y), std::hypot(b.x, b.y));
    }
    const double s_ss = std::max(c0_second, c1_second), s_st = 1.5 * (c0_first + c1_first),
                 s_tt = 6 * (farthest + d.inlet_radius);
    const double M2 = (s_ss + s_tt) / 2 + std::sqrt(std::pow((s_ss - s_tt) / 2, 2) + s_st * s_st);
    double dt = 0;
    for(int j = 0; j < stations; ++j)
      dt = std::max(dt, d.station(j + 1, stations) - d.station(j, stations));
    const double ds = 1.0 / d.segments(k, h);
    const double rho2 = (ds * ds + dt * dt) / 4;
    deviation[patch_of_piece[k]] = std::max(deviation[patch_of_piece[k]], M2 * rho2 / 2);
  }
  e.volume_tolerance = 1e-10 * e.volume;
  for(const auto& [patch, delta] : deviation)
    e.volume_tolerance += wall_area[patch] * delta;
  for(const char* wall : {"wall_outer", "wall_inner", "wall_sides"})
    for(const char* end : {"inlet", "outlet"})
      e.sharp_between.emplace_back(wall, end);
  e.on_surface["inlet"] = [](const Point& p) { return p.x(); };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - d.length; };
  return e;
}

TEST(Gallery, TransitionDuct)
{
  namespace G = SSM::internal::gallery;
  G::Transition_duct_shape d;
  check_surface("transition_duct", transition_duct_expected(d, 128, SSM::make_gallery_surface("transition_duct")));
  G::Transition_duct_shape wide;
  wide.exit_angle = 90 * pi / 180, wide.exit_offset = 1, wide.length = 1.5, wide.exit_height = 0.05;
  const std::string spec = "transition_duct?exit_angle=90&exit_offset=1&length=1.5&exit_height=0.05&resolution=16";
  check_surface(spec, transition_duct_expected(wide, 16, SSM::make_gallery_surface(spec)));
}

// lobed_mixer: the casing's cylinder minus the plug (a cylinder and a
// half-spheroid tail, semi-axes tail and r_p: 2/3 pi r_p^2 tail) minus the
// mixer wall, whose volume is int int t(x) r(x, phi) dphi dx =
// 2 pi R int t dx (the lobes' cos(N phi) integrates to 0). The thickness is
// t0 up to the wedge of length L_w = t0 / tan(w / 2), then the parabola
// t0 - c u^2 with c L_w^2 = t0 (it closes at the trailing edge), so
// int t dx = t0 L_mixer - t0 L_w / 3.
// Mixer faces: structured grid of S(x, phi) = (x, r sin phi, r cos phi),
// steps dx = L_mixer / stations, dphi = 2 pi / resolution, off S by at most
// (M2 / 2) rho^2 as for the duct, with |S_phiphi| <= A N^2 + 2 A N + r_max,
// |S_xx| <= |A''| + |t''| / 2 <= 6 A / L^2 + c, |S_xphi| <= |A'| (N + 1) + |t'| / 2
// <= 1.5 A (N + 1) / L + tan(w / 2).
struct Mixer
{
  int lobes = 6, resolution = 192;
  double amplitude = 0.12, radius = 0.6, thickness = 0.04, mixer_length = 1.5, casing = 1, plug = 0.25,
         tail = 0.7, length = 3, wedge_degrees = 30;
};

Expected lobed_mixer_expected(const Mixer& m, const Surface& s)
{
  Expected e;
  e.patch_names = {"inlet_core", "inlet_bypass", "outlet", "casing", "mixer", "plug"};
  const double half_wedge_tangent = std::tan(m.wedge_degrees * pi / 360);
  const double wedge_length = m.thickness / half_wedge_tangent, closing = m.thickness / (wedge_length * wedge_length);
  e.volume = pi * m.casing * m.casing * m.length - pi * m.plug * m.plug * (m.mixer_length + 2. / 3 * m.tail) -
             2 * pi * m.radius * m.thickness * (m.mixer_length - wedge_length / 3);
  SSM::internal::gallery::Lobed_mixer_shape shape;
  shape.length = m.mixer_length, shape.radius = m.radius;
  const int stations = shape.stations(m.resolution);
  const double A = m.amplitude, N = m.lobes, L = m.mixer_length;
  const double s_pp = A * N * N + 2 * A * N + m.radius + A + m.thickness / 2, s_xx = 6 * A / (L * L) + closing,
               s_xp = 1.5 * A * (N + 1) / L + half_wedge_tangent;
  const double M2 = (s_pp + s_xx) / 2 + std::sqrt(std::pow((s_pp - s_xx) / 2, 2) + s_xp * s_xp);
  const double dx = L / stations, dphi = 2 * pi / m.resolution;
  double mixer_area = 0;
  for(auto f : faces(s.mesh()))
    if(s.patch_names()[s.patch(f)] == "mixer")
      mixer_area += CGAL::to_double(PMP::face_area(f, s.mesh()));
  const double tail_curvature = std::max({m.tail / (m.plug * m.plug), m.plug / (m.tail * m.tail), 1 / m.plug});
  e.volume_tolerance = mixer_area * M2 * (dx * dx + dphi * dphi) / 8 +
                       tessellation_bound(s, {{"casing", 1 / m.casing}, {"plug", tail_curvature}}) +
                       1e-10 * e.volume;
  e.sharp_between = {{"inlet_core", "plug"},
                     {"inlet_core", "mixer"},
                     {"inlet_bypass", "mixer"},
                     {"inlet_bypass", "casing"},
                     {"outlet", "casing"}};
  e.sharp_lines_inside["mixer"] = 1; // the trailing edge, a closed lobed loop
  e.on_surface["inlet_core"] = [](const Point& p) { return p.x(); };
  e.on_surface["inlet_bypass"] = [](const Point& p) { return p.x(); };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - m.length; };
  e.on_surface["casing"] = [=](const Point& p) { return std::hypot(p.y(), p.z()) - m.casing; };
  shape.lobes = m.lobes, shape.amplitude = m.amplitude, shape.thickness = m.thickness;
  shape.trailing_edge_wedge = m.wedge_degrees * pi / 180;
  e.on_surface["mixer"] = [=](const Point& p) { // on the inner or the outer face
    const double r = std::hypot(p.y(), p.z()), phi = std::atan2(p.y(), p.z());
    return std::min(std::abs(r - shape.face_radius(p.x(), phi, -1)), std::abs(r - shape.face_radius(p.x(), phi, 1)));
  };
  e.on_surface["plug"] = [=](const Point& p) {
    const double r = std::hypot(p.y(), p.z());
    if(p.x() <= m.mixer_length)
      return r - m.plug;
    const double u = (p.x() - m.mixer_length) / m.tail, v = r / m.plug;
    return (u * u + v * v - 1) * std::min(m.tail, m.plug);
  };
  e.on_surface_tolerance = 1e-12;
  return e;
}

TEST(Gallery, LobedMixer)
{
  check_surface("lobed_mixer", lobed_mixer_expected(Mixer(), SSM::make_gallery_surface("lobed_mixer")));
  Mixer m;
  m.lobes = 12, m.amplitude = 0.05, m.resolution = 96, m.thickness = 0.005, m.tail = 0.01;
  const std::string spec = "lobed_mixer?lobes=12&amplitude=0.05&resolution=96&mixer_thickness=0.005&tail_length=0.01";
  check_surface(spec, lobed_mixer_expected(m, SSM::make_gallery_surface(spec)));
  Mixer blunt; // a thick wall closing in a wide wedge
  blunt.thickness = 0.1, blunt.wedge_degrees = 60, blunt.resolution = 64;
  const std::string wide = "lobed_mixer?mixer_thickness=0.1&trailing_edge_wedge=60&resolution=64";
  check_surface(wide, lobed_mixer_expected(blunt, SSM::make_gallery_surface(wide)));
  Mixer flat;
  flat.amplitude = 0, flat.lobes = 2, flat.resolution = 16;
  const std::string round = "lobed_mixer?amplitude=0&lobes=2&resolution=16";
  check_surface(round, lobed_mixer_expected(flat, SSM::make_gallery_surface(round)));
}

// wing_pylon_nacelle: the half box minus the wing (span x section area),
// the nacelle ring (Pappus), the spheroid and the pylon. The pylon is the
// vertical prism over its plan-view section P (half-thickness h_p(x), centred
// on y_n) between the nacelle's top z_n + sqrt(r_o(x)^2 - eta^2) and the wing's
// lower surface -h_w(x), which meet it nowhere else, so the four volumes do
// not overlap: V_pylon = int dx int_{-h_p}^{h_p} (-h_w - z_n - sqrt(r_o^2 - eta^2)) deta
// = int [2 h_p (-h_w - z_n) - h_p sqrt(r_o^2 - h_p^2) - r_o^2 asin(h_p / r_o)] dx
// (integrated in u = sqrt((x - x_p) / c_p), smooth).
struct Installed
{
  double span = 3, wing_thickness = 0.12, nacelle_y = 1.2, nacelle_drop = 0.45, nacelle_radius = 0.25,
         pylon_chord = 0.5, farfield = 3;
};

Expected wing_pylon_nacelle_expected(const Installed& w, const Surface& s)
{
  namespace G = SSM::internal::gallery;
  Expected e;
  e.patch_names = {"wing", "pylon", "nacelle", "centerbody", "inlet", "outlet", "symmetry", "farfield"};
  // the fixed shapes of the case: nacelle lip at x = -0.3, length 1, wall
  // thickness 0.15; centerbody 0.4 radius x 1 long, centred 0.9 behind the
  // lip; pylon from x = 0.1, thickness 0.12.
  const double x_lead = -0.3, c_n = 1, t_n = 0.15, R = w.nacelle_radius, b = 0.4 * R, a = 0.5;
  const double x_p = 0.1, c_p = w.pylon_chord, t_p = 0.12, y_n = w.nacelle_y, z_n = -w.nacelle_drop;
  auto h_w = [&](double x) { return G::naca_half_thickness(x, w.wing_thickness); };
  auto r_o = [&](double x) { return R + c_n * G::naca_half_thickness((x - x_lead) / c_n, t_n); };
  const double pylon = integrate([&](double u) {
    const double x = x_p + c_p * u * u, h_p = c_p * G::naca_half_thickness(u * u, t_p), r = r_o(x);
    return (2 * h_p * (-h_w(x) - z_n) - h_p * std::sqrt(r * r - h_p * h_p) - r * r * std::asin(h_p / r)) * 2 * c_p * u;
  }, 0, 1);
  const double outer = R + 0.51 * t_n * c_n;
  const double x_min = x_lead - w.farfield, x_max = std::max(1., x_lead + 0.9 + a) + 1.5 * w.farfield;
  const double z_min = z_n - outer - w.farfield, z_max = w.farfield, y_max = w.span + w.farfield;
  const double box = (x_max - x_min) * y_max * (z_max - z_min);
  e.volume = box - w.span * naca_area(1, w.wing_thickness) - 2 * pi * R * naca_area(c_n, t_n) -
             4. / 3 * pi * a * b * b - pylon;
  const double wall = std::max(largest_curvature(G::naca_section(c_n, t_n, 100000)), 1 / (R - 0.51 * t_n * c_n));
  e.volume_tolerance =
    tessellation_bound(s, {{"wing", largest_curvature(G::naca_section(1, w.wing_thickness, 100000))},
                           {"pylon", largest_curvature(G::naca_section(c_p, t_p, 100000))},
                           {"nacelle", wall},
                           {"centerbody", std::max(a / (b * b), 1 / b)}}) +
    1e-10 * box;
  e.sharp_between = {{"wing", "symmetry"},     {"wing", "pylon"},        {"pylon", "nacelle"},
                     {"symmetry", "inlet"},    {"symmetry", "outlet"},   {"symmetry", "farfield"},
                     {"inlet", "farfield"},    {"outlet", "farfield"}};
  e.sharp_lines_inside["wing"] = 1;     // trailing edge and tip edge, joined at the tip
  e.sharp_lines_inside["pylon"] = 1;    // trailing edge
  e.sharp_lines_inside["nacelle"] = 1;  // trailing edge circle
  e.sharp_lines_inside["farfield"] = 2; // box edges between its faces
  e.on_surface["symmetry"] = [](const Point& p) { return p.y(); };
  e.on_surface["inlet"] = [=](const Point& p) { return p.x() - x_min; };
  e.on_surface["outlet"] = [=](const Point& p) { return p.x() - x_max; };
  e.on_surface["wing"] = [=](const Point& p) { return std::abs(p.z()) - h_w(p.x()); };
  e.on_surface["pylon"] = [=](const Point& p) {
    return std::abs(p.y() - y_n) - c_p * G::naca_half_thickness((p.x() - x_p) / c_p, t_p);
  };
  e.on_surface["nacelle"] = [=](const Point& p) {
    return std::abs(std::hypot(p.y() - y_n, p.z() - z_n) - R) - c_n * G::naca_half_thickness((p.x() - x_lead) / c_n, t_n);
  };
  e.on_surface["centerbody"] = [=](const Point& p) {
    const double u = (p.x() - (x_lead + 0.9)) / a, v = std::hypot(p.y() - y_n, p.z() - z_n) / b;
    return (u * u + v * v - 1) * b;
  };
  e.on_surface_tolerance = 1e-12;
  return e;
}

TEST(Gallery, WingPylonNacelle)
{
  check_surface("wing_pylon_nacelle",
                wing_pylon_nacelle_expected(Installed(), SSM::make_gallery_surface("wing_pylon_nacelle")));
  Installed w;
  w.span = 1.5, w.wing_thickness = 0.24, w.nacelle_y = 0.6, w.nacelle_drop = 0.5, w.nacelle_radius = 0.2,
  w.pylon_chord = 0.55, w.farfield = 1;
  const std::string spec = "wing_pylon_nacelle?span=1.5&wing_thickness=0.24&nacelle_y=0.6&nacelle_drop=0.5&"
                           "nacelle_radius=0.2&pylon_chord=0.55&farfield=1&resolution=12";
  check_surface(spec, wing_pylon_nacelle_expected(w, SSM::make_gallery_surface(spec)));
}

// pipe_bend: a circular pipe (radius r) along x, an arc of radius R about
// (0, R, 0) turning by theta, then straight again. The polygonal sections
// sweep the volume pi r^2 (L_in + R theta + L_out) (Pappus for the bend,
// whose sections' centroid is on the centre line) up to the tessellation
// error, bounded with the wall's largest normal curvature, max(1/r, 1/(R - r)).
Expected pipe_bend_expected(double r, double R, double angle_degrees, double inlet_length, double outlet_length)
{
  Expected e;
  e.patch_names = {"inlet", "outlet", "wall_inner", "wall_outer"};
  const double theta = angle_degrees * pi / 180;
  e.volume = pi * r * r * (inlet_length + R * theta + outlet_length);
  for(const char* end : {"inlet", "outlet"})
    for(const char* wall : {"wall_inner", "wall_outer"})
      e.sharp_between.emplace_back(end, wall);
  const Point arc_end(R * std::sin(theta), R * (1 - std::cos(theta)), 0);
  const K::Vector_3 end_tangent(std::cos(theta), std::sin(theta), 0);
  const Point outlet_centre = arc_end + end_tangent * outlet_length;
  const auto to_centre_line = [=](const Point& p) {
    const auto to_segment = [&](const Point& a, const K::Vector_3& t, double length) {
      const double s = std::max(0., std::min(length, CGAL::to_double((p - a) * t)));
      return std::sqrt(CGAL::squared_distance(p, a + t * s));
    };
    double d = std::min(to_segment(Point(-inlet_length, 0, 0), K::Vector_3(1, 0, 0), inlet_length),
                        to_segment(arc_end, end_tangent, outlet_length));
    const double t = std::atan2(p.x(), R - p.y()); // the arc's angle of p's direction from (0, R)
    if(t >= 0 && t <= theta)
      d = std::min(d, std::sqrt(CGAL::squared_distance(p, Point(R * std::sin(t), R * (1 - std::cos(t)), 0))));
    return d;
  };
  for(const char* wall : {"wall_inner", "wall_outer"})
    e.on_surface[wall] = [=](const Point& p) { return to_centre_line(p) - r; };
  e.on_surface["inlet"] = [=](const Point& p) { return p.x() + inlet_length; };
  e.on_surface["outlet"] = [=](const Point& p) { return CGAL::to_double((p - outlet_centre) * end_tangent); };
  return e;
}

TEST(Gallery, PipeBend)
{
  const auto check = [](const std::string& spec, double r, double R, double angle, double in, double out) {
    Expected e = pipe_bend_expected(r, R, angle, in, out);
    const double kappa = std::max(1 / r, 1 / (R - r));
    e.volume_tolerance =
      tessellation_bound(SSM::make_gallery_surface(spec), {{"wall_inner", kappa}, {"wall_outer", kappa}}) +
      1e-10 * e.volume;
    e.on_surface_tolerance = 1e-12 * (in + R + out);
    check_surface(spec, e);
  };
  check("pipe_bend", 0.5, 1.5, 90, 1, 1);
  check("pipe_bend?roll=90&angle=180&bend_radius=0.7&resolution=16", 0.5, 0.7, 180, 1, 1);
  // the seams: on the bend plane's normal side with roll=0, in the bend plane with roll=90
  for(const double roll : {0., 90.}) {
    const Surface s = SSM::make_gallery_surface("pipe_bend?roll=" + std::to_string(int(roll)));
    const int inner = s.find_patch("wall_inner"), outer = s.find_patch("wall_outer");
    double largest_z = 0;
    for(auto h : halfedges(s.mesh()))
      if(s.patch(face(h, s.mesh())) == inner && !is_border(opposite(h, s.mesh()), s.mesh()) &&
         s.patch(face(opposite(h, s.mesh()), s.mesh())) == outer)
        largest_z = std::max(largest_z, std::abs(s.mesh().point(target(h, s.mesh())).z()));
    EXPECT_NEAR(largest_z, roll == 0 ? 0.5 : 0, 1e-12) << "roll " << roll;
  }
  EXPECT_THROW(SSM::make_gallery_surface("pipe_bend?bend_radius=0.55"), SSM::Input_error);
}

// Close walls. two_spheres: the box minus two spheres (inscribed
// tessellations: the tessellation bound with curvature 1/r); the gap between
// their facing poles is exact.
TEST(Gallery, TwoSpheres)
{
  for(const std::string spec : {"two_spheres", "two_spheres?radius=1&gap=0.1&farfield=0.5&resolution=16"}) {
    SCOPED_TRACE(spec);
    const auto values = SSM::internal::gallery::parse_gallery_spec(spec, SSM::gallery_cases());
    const double r = values["radius"], gap = values["gap"], far = values["farfield"] * 2 * r;
    const double half_x = 2 * r + gap / 2 + far, half_yz = r + far;
    Expected e;
    e.patch_names = {"inlet", "outlet", "farfield", "sphere1", "sphere2"};
    const double box = 2 * half_x * 4 * half_yz * half_yz;
    e.volume = box - 2 * 4. / 3 * pi * r * r * r;
    e.volume_tolerance =
      tessellation_bound(SSM::make_gallery_surface(spec), {{"sphere1", 1 / r}, {"sphere2", 1 / r}}) + 1e-10 * box;
    for(const char* end : {"inlet", "outlet"})
      e.sharp_between.emplace_back(end, "farfield");
    e.sharp_lines_inside["farfield"] = 4; // the box edges along x between its four far-field faces
    for(int k = 0; k < 2; ++k) {
      const double centre = (k == 0 ? -1 : 1) * (r + gap / 2);
      e.on_surface[k == 0 ? "sphere1" : "sphere2"] = [=](const Point& p) {
        return std::sqrt(CGAL::square(p.x() - centre) + CGAL::square(p.y()) + CGAL::square(p.z())) - r;
      };
    }
    e.on_surface["inlet"] = [=](const Point& p) { return p.x() + half_x; };
    e.on_surface["outlet"] = [=](const Point& p) { return p.x() - half_x; };
    e.on_surface["farfield"] = [=](const Point& p) { return std::max(std::abs(p.y()), std::abs(p.z())) - half_yz; };
    check_surface(spec, e);
    // the facing poles are the gap apart
    const Surface s = SSM::make_gallery_surface(spec);
    double inner[2] = {-1e300, 1e300};
    for(auto v : vertices(s.mesh())) {
      const Point& q = s.mesh().point(v);
      if(std::abs(q.y()) + std::abs(q.z()) < 1e-12 && std::abs(q.x()) < r) {
        if(q.x() < 0)
          inner[0] = std::max(inner[0], q.x());
        else
          inner[1] = std::min(inner[1], q.x());
      }
    }
    EXPECT_NEAR(inner[1] - inner[0], gap, 1e-12);
  }
}

// cylinder_near_floor: the slab minus the cylinder (an inscribed polygon),
// the cylinder `gap` above the floor.
TEST(Gallery, CylinderNearFloor)
{
  const double r = 0.5, gap = 0.05, upstream = 4, downstream = 8, height = 4, thickness = 0.5;
  const int resolution = 192;
  Expected e;
  e.patch_names = {"sides", "inlet", "outlet", "floor", "top", "cylinder"};
  const double exact_hole = pi * r * r * thickness;
  const double polygon_hole = resolution / 2. * std::sin(2 * pi / resolution) * r * r * thickness;
  const double box = (upstream + downstream) * (r + gap + height) * thickness;
  e.volume = box - exact_hole;
  e.volume_tolerance = exact_hole - polygon_hole + 1e-10 * box;
  e.sharp_between = {{"sides", "inlet"}, {"sides", "outlet"}, {"sides", "floor"}, {"sides", "top"},
                     {"sides", "cylinder"}, {"inlet", "floor"}, {"inlet", "top"}, {"outlet", "floor"},
                     {"outlet", "top"}};
  e.on_surface["cylinder"] = [=](const Point& p) { return std::hypot(p.x(), p.y()) - r; };
  e.on_surface["floor"] = [=](const Point& p) { return p.y() + r + gap; };
  e.on_surface["top"] = [=](const Point& p) { return p.y() - height; };
  e.on_surface["sides"] = [=](const Point& p) { return std::min(std::abs(p.z()), std::abs(p.z() - thickness)); };
  check_surface("cylinder_near_floor", e);
  double lowest = 1e300;
  const Surface s = SSM::make_gallery_surface("cylinder_near_floor");
  for(auto f : faces(s.mesh()))
    if(s.patch(f) == s.find_patch("cylinder"))
      for(auto v : vertices_around_face(halfedge(f, s.mesh()), s.mesh()))
        lowest = std::min(lowest, s.mesh().point(v).y());
  EXPECT_NEAR(lowest - (-(r + gap)), gap, 1e-12); // the gap between the cylinder and the floor
}

// slotted_wing: the slab minus the two extruded sections (planar and ruled
// faces only: the volume is exact), the slot as wide as asked.
TEST(Gallery, SlottedWing)
{
  namespace G = SSM::internal::gallery;
  for(const std::string spec : {"slotted_wing", "slotted_wing?slot=0.005&deflection=35&resolution=32"}) {
    SCOPED_TRACE(spec);
    const auto values = G::parse_gallery_spec(spec, SSM::gallery_cases());
    const Surface s = SSM::make_gallery_surface(spec);
    const double far = values["farfield"], t = values["thickness"];
    // the sections: the boundary loops of the elements on the face z = 0
    std::map<int, std::vector<Point>> at_zero;
    for(auto f : faces(s.mesh())) {
      const int patch = s.patch(f);
      if(patch != s.find_patch("main") && patch != s.find_patch("flap"))
        continue;
      for(auto v : vertices_around_face(halfedge(f, s.mesh()), s.mesh()))
        if(s.mesh().point(v).z() == 0)
          at_zero[patch].push_back(s.mesh().point(v));
    }
    ASSERT_EQ(at_zero.size(), 2u);
    Expected e;
    e.patch_names = {"sides", "inlet", "outlet", "farfield", "main", "flap"};
    // the elements' sections: the holes in the face z = 0 of the sides patch
    const int sides = s.find_patch("sides");
    double sides_area = 0;
    for(auto f : faces(s.mesh()))
      if(s.patch(f) == sides && s.mesh().point(target(halfedge(f, s.mesh()), s.mesh())).z() == 0)
        sides_area += std::sqrt(CGAL::to_double(CGAL::squared_area(
          s.mesh().point(source(halfedge(f, s.mesh()), s.mesh())), s.mesh().point(target(halfedge(f, s.mesh()), s.mesh())),
          s.mesh().point(target(next(halfedge(f, s.mesh()), s.mesh()), s.mesh())))));
    const double holes = (1 + 3 * far) * 2 * far - sides_area;
    EXPECT_GT(holes, 0.08); // about the two NACA 0012 areas, 0.0822 (1 + flap_chord^2)
    EXPECT_LT(holes, 0.0822 * (1 + std::pow(values["flap_chord"], 2)) * 1.01);
    e.volume = (1 + 3 * far) * 2 * far * t - holes * t;
    e.volume_tolerance = 1e-9 * e.volume;
    e.sharp_between = {{"sides", "main"}, {"sides", "flap"}, {"sides", "inlet"}, {"sides", "outlet"},
                       {"sides", "farfield"}, {"inlet", "farfield"}, {"outlet", "farfield"}};
    e.sharp_lines_inside = {{"main", 1}, {"flap", 1}}; // the trailing edges
    e.on_surface["sides"] = [=](const Point& p) { return std::min(std::abs(p.z()), std::abs(p.z() - t)); };
    e.on_surface["farfield"] = [=](const Point& p) { return std::abs(p.y()) - far; };
    check_surface(spec, e);
    // the slot: the least distance between the two sections at z = 0
    const auto& a = at_zero.begin()->second;
    const auto& b = std::next(at_zero.begin())->second;
    double least = 1e300;
    for(const Point& p : a)
      for(const Point& q : b)
        least = std::min(least, std::sqrt(CGAL::squared_distance(p, q)));
    EXPECT_GE(least, values["slot"] * (1 - 1e-6)); // vertex to vertex: at least the slot (measured to segments)
    EXPECT_LE(least, values["slot"] * 3);
  }
  EXPECT_THROW(SSM::make_gallery_surface("slotted_wing?slot=0.5"), SSM::Input_error); // out of its range
}

// `merged=1`: the same surface with the patches of a kind under one name; the
// viscous patches keep theirs.
TEST(Gallery, MergedByKind)
{
  for(const auto& c : SSM::gallery_cases()) {
    SCOPED_TRACE(c.name);
    const Surface plain = SSM::make_gallery_surface(c.name), merged = SSM::make_gallery_surface(c.name + "?merged=1");
    const SSM::Gallery_case merged_case = SSM::gallery_case_of_spec(c.name + "?merged=1");
    EXPECT_EQ(merged.patch_names(), merged_case.patch_names);
    EXPECT_LT(merged.number_of_patches(), plain.number_of_patches());
    EXPECT_EQ(merged_case.viscous_patches, c.viscous_patches);
    ASSERT_EQ(merged.mesh().number_of_faces(), plain.mesh().number_of_faces());
    ASSERT_EQ(merged.mesh().number_of_vertices(), plain.mesh().number_of_vertices());
    for(auto f : faces(plain.mesh())) {
      const std::string& before = plain.patch_names()[std::size_t(plain.patch(f))];
      const auto kind = c.merged_by_kind.find(before);
      ASSERT_EQ(merged.patch_names()[std::size_t(merged.patch(f))], kind == c.merged_by_kind.end() ? before : kind->second);
    }
    for(auto v : vertices(plain.mesh()))
      ASSERT_EQ(merged.mesh().point(v), plain.mesh().point(v));
  }
  // sizes given by patch name follow the merge (the finer of the merged patches)
  const SSM::Gallery_case wing = SSM::gallery_case_of_spec("wing_pylon_nacelle?merged=1");
  EXPECT_EQ(wing.patch_edge_lengths.count("symmetry"), 1u);
  EXPECT_EQ(std::count(wing.patch_names.begin(), wing.patch_names.end(), "farfield"), 1);
  EXPECT_EQ(std::count(wing.patch_names.begin(), wing.patch_names.end(), "inlet"), 0);
}

TEST(Gallery, BadSpecificationsNameTheFault)
{
  auto expect_error = [](const std::string& spec, const std::vector<std::string>& words) {
    try {
      SSM::make_gallery_surface(spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch(const SSM::Input_error& e) {
      const std::string what = e.what();
      for(const std::string& w : words)
        EXPECT_NE(what.find(w), std::string::npos) << "'" << what << "' does not mention " << w;
    }
  };
  expect_error("no_such_case", {"no_such_case", "box_cylinder", "leaned_cylinder"});
  expect_error("gallery:box_cylinder?colour=3", {"colour", "angle", "resolution"});
  expect_error("box_cylinder?angle=abc", {"angle", "abc", "not a finite number"});
  expect_error("box_cylinder?angle=", {"angle", "not a finite number"});
  expect_error("box_cylinder?angle=nan", {"angle", "nan"});
  expect_error("box_cylinder?angle=5", {"angle", "5", "[10, 90]"});
  expect_error("box_cylinder?angle=45&angle=50", {"angle", "twice"});
  expect_error("box_cylinder?half=0.5", {"half", "whole number"});
  expect_error("box_cylinder?resolution=100.5", {"resolution", "whole number"});
  expect_error("box_cylinder?angle=45&", {"parameter=value"});
  expect_error("box_cylinder?angle", {"angle", "parameter=value"});
  expect_error("box_cylinder?=3", {"parameter=value"});
  expect_error("box_cylinder?angle=10&length=4", {"length", "too short"});
  expect_error("box_cylinder?radius=1", {"radius", "width"});
  expect_error("cylinder_slab?upstream=0.5", {"upstream", "radius"});
  expect_error("annular_cascade?blades=400", {"wider than the passage"});
  expect_error("annular_cascade?upstream=0.1", {"upstream", "inlet"});
  expect_error("annular_cascade?casing_radius=0.81", {"casing_radius", "hub_radius"});
  expect_error("turbine_vane?pitch=0.2", {"pitch", "too small"});
  expect_error("half_nacelle?centerbody_radius=0.49", {"centerbody", "touches"});
  expect_error("half_nacelle?farfield=0.5", {"farfield"});
  expect_error("transition_duct?exit_height=3", {"exit_height", "exit_radius"});
  expect_error("lobed_mixer?amplitude=0.4", {"lobes", "plug"});
  expect_error("lobed_mixer?length=2", {"tail", "outlet"});
  expect_error("lobed_mixer?trailing_edge_wedge=5&mixer_thickness=0.1", {"wedge", "mixer_length"});
  expect_error("wing_pylon_nacelle?nacelle_y=2.9", {"nacelle", "tip"});
  expect_error("wing_pylon_nacelle?nacelle_drop=0.3", {"nacelle_drop", "pylon"});
}

TEST(Gallery, TaggedStlRoundTripsPatchesAndCoordinates)
{
  const Surface s = SSM::make_gallery_surface("leaned_cylinder?resolution=24");
  std::stringstream stl;
  SSM::write_tagged_stl(stl, s);
  // Read it back by hand: solids in patch order, one facet per face of the
  // patch, coordinates exactly the doubles of the mesh.
  std::vector<std::string> solids;
  std::map<std::string, std::size_t> facets;
  std::multiset<std::array<double, 3>> written, expected;
  std::string word, current;
  while(stl >> word) {
    if(word == "solid") {
      stl >> current;
      solids.push_back(current);
    } else if(word == "facet") {
      ++facets[current];
    } else if(word == "vertex") {
      std::array<double, 3> p;
      stl >> p[0] >> p[1] >> p[2];
      written.insert(p);
    } else if(word == "endsolid") {
      std::string name;
      stl >> name;
      EXPECT_EQ(name, current);
    }
  }
  EXPECT_EQ(solids, s.patch_names());
  const Mesh& mesh = s.mesh();
  std::map<std::string, std::size_t> faces_per_patch;
  for(auto f : faces(mesh)) {
    ++faces_per_patch[s.patch_names()[s.patch(f)]];
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      expected.insert({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  }
  EXPECT_EQ(facets, faces_per_patch);
  EXPECT_TRUE(written == expected);

  Surface bad = s;
  bad.patch_names()[0] = "two words";
  std::stringstream sink;
  EXPECT_THROW(SSM::write_tagged_stl(sink, bad), SSM::Input_error);
  EXPECT_THROW(SSM::write_tagged_stl("/nonexistent-folder/x.stl", s), SSM::Input_error);
}

#ifdef SSM3_SSMESH
namespace {
int run(const std::string& command) { return WEXITSTATUS(std::system((command + " > /dev/null 2>&1").c_str())); }
} // namespace

TEST(Gallery, CommandLineListsAndWrites)
{
  const std::string ssmesh = SSM3_SSMESH;
  const std::string listing = std::string(SSM3_TEST_OUTPUT_DIR) + "/gallery_listing.txt";
  ASSERT_EQ(WEXITSTATUS(std::system((ssmesh + " gallery > " + listing).c_str())), 0);
  std::ifstream in(listing);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for(const auto& c : SSM::gallery_cases()) {
    EXPECT_NE(text.find(c.name + "\n"), std::string::npos) << c.name << " not listed";
    for(const auto& p : c.parameters)
      EXPECT_NE(text.find(p.name + " = "), std::string::npos) << c.name << "." << p.name << " not listed";
  }
  const std::string stl = std::string(SSM3_TEST_OUTPUT_DIR) + "/gallery_box_cylinder.stl";
  std::remove(stl.c_str());
  EXPECT_EQ(run(ssmesh + " gallery 'box_cylinder?resolution=32' -o " + stl), 0);
  std::ifstream written(stl);
  std::string first;
  written >> first;
  EXPECT_EQ(first, "solid");
  EXPECT_EQ(run(ssmesh + " gallery no_such_case"), 2);
  EXPECT_EQ(run(ssmesh + " gallery 'box_cylinder?angle=1'"), 2);
  EXPECT_EQ(run(ssmesh + " gallery box_cylinder -o " + stl + ".vtu"), 2);
  EXPECT_EQ(run(ssmesh + " gallery box_cylinder --bogus"), 2);
}
#endif
