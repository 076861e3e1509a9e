// Compares the two surface meshers of mesh_surface() on every gallery case:
// Mesh_3 (polyhedral domain with features, surface only) and PMP isotropic
// remeshing, each raw and after the angle-improvement pass, at the same
// target edge length and curvature tolerance. Prints one markdown table row
// per case and mesher: triangles, time, min/max angle, min angle away from
// B-rep vertices, chordal deviation, validity.
//
// usage: compare_surface_meshers [LENGTH_FRACTION [TOLERANCE_FRACTION]]
//   target edge length = min(LENGTH_FRACTION x bbox diagonal, shortest B-rep edge), default 0.05
//   curvature tolerance = TOLERANCE_FRACTION x bbox diagonal, default 0.001 (0: none)
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/surface_mesh_quality.h>

#include <CGAL/Real_timer.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv)
{
  const double length_fraction = argc > 1 ? std::atof(argv[1]) : 0.05;
  const double tolerance_fraction = argc > 2 ? std::atof(argv[2]) : 0.001;
  std::printf("| case | mesher | triangles | time (s) | min angle | min angle off corners | max angle | deviation / bbox | valid |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for(const SSM::Gallery_case& c : SSM::gallery_cases()) {
    CGAL::Real_timer brep_timer;
    brep_timer.start();
    const SSM::Brep<K> brep(SSM::make_gallery_surface<K>(c.name));
    brep_timer.stop();
    double shortest = brep.bbox_diagonal();
    for(const auto& e : brep.edges())
      shortest = (std::min)(shortest, e.length);
    SSM::internal::Surface_sizing sizing;
    sizing.target_edge_length = (std::min)(length_fraction * brep.bbox_diagonal(), shortest);
    sizing.curvature_tolerance = tolerance_fraction * brep.bbox_diagonal();
    const auto lengths = SSM::internal::surface_edge_lengths(brep, sizing);
    for(int mesher = 0; mesher < 2; ++mesher)
      for(int improved = 0; improved < 2; ++improved) {
        CGAL::Real_timer timer;
        timer.start();
        SSM::Classified_surface_mesh<K> out;
        std::string failure;
        try {
          out = mesher == 0 ? SSM::internal::mesh_brep_surfaces_with_Mesh_3(brep, lengths, sizing)
                            : SSM::internal::remesh_brep_surfaces(brep, lengths, 5);
          if(improved)
            SSM::internal::improve_surface_mesh(brep, out, 10);
        } catch(const SSM::Error& e) {
          failure = e.what();
        }
        timer.stop();
        const std::string name = std::string(mesher == 0 ? "Mesh_3" : "PMP remeshing") + (improved ? " + improve" : "");
        if(!failure.empty()) {
          std::printf("| %s | %s | failed: %s |\n", c.name.c_str(), name.c_str(), failure.c_str());
          continue;
        }
        const auto q = SSM::measure_surface_mesh_quality(out, brep);
        const bool valid = q.closed && q.manifold && !q.self_intersecting && q.preserved_edges == q.edges &&
                           q.misclassified_vertices == 0 && q.max_vertex_distance <= 1e-9 * q.bbox_diagonal;
        std::printf("| %s | %s | %zu | %.2f | %.1f | %.1f | %.1f | %.1e | %s |\n", c.name.c_str(), name.c_str(),
                    q.triangles, timer.time() + brep_timer.time(), q.min_angle, q.min_angle_away_from_corners,
                    q.max_angle, q.max_face_deviation / q.bbox_diagonal,
                    valid ? "yes" : (q.self_intersecting ? "no: self-intersecting" : "no"));
        std::fflush(stdout);
      }
  }
  return 0;
}
