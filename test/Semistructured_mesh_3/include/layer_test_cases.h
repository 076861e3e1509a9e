// The gallery cases the layer tests inflate: the B-rep and a coarse surface
// mesh of each, built once per test program.
#ifndef SSM3_TEST_LAYER_TEST_CASES_H
#define SSM3_TEST_LAYER_TEST_CASES_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace layer_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace SSM = CGAL::Semistructured_mesh_3;

struct Case
{
  std::unique_ptr<SSM::Brep<K>> brep;
  SSM::Classified_surface_mesh<K> surface;
  std::vector<std::string> viscous;
  double cylinder_diameter = 0.5;
};

/// The B-rep and surface mesh of a gallery case (coarse: tests must be fast).
inline const Case& gallery_case(const std::string& spec, double edge_length = 0.08)
{
  static std::map<std::string, std::unique_ptr<Case>> cache;
  const std::string key = spec + "#" + std::to_string(edge_length);
  auto found = cache.find(key);
  if(found != cache.end())
    return *found->second;
  auto c = std::make_unique<Case>();
  c->brep = std::make_unique<SSM::Brep<K>>(SSM::make_gallery_surface<K>(spec));
  c->surface = SSM::mesh_surface(*c->brep, SSM::parameters::target_edge_length(edge_length));
  c->viscous = {"floor", "cylinder"};
  return *cache.emplace(key, std::move(c)).first->second;
}

} // namespace layer_test

#endif
