// Runs the stages of make_semistructured_mesh_3() one by one, each a public
// function, on the gallery's leaned cylinder on a viscous floor: the sizing
// field, the surface, the layers, the prism checks, the patch
// re-triangulation, the front, the fill and the boundary of the finished
// mesh, then the exact check. A caller can stop after any stage, look at its
// result, or change it before the next. The mesh is the one
// make_semistructured_mesh_3() makes with the same parameters (the program
// checks it), and is written as .vtu.
// Usage: mesh_stage_by_stage [OUT.vtu]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/interior_front.h>
#include <CGAL/Semistructured_mesh_3/make_sizing_field.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>
#include <CGAL/Semistructured_mesh_3/retriangulate_patches.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  namespace P = SSM::parameters;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::string output = argc > 1 ? argv[1] : "mesh_stage_by_stage.vtu";
  try {
    const SSM::Brep<K> brep(SSM::make_gallery_surface<K>("gallery:leaned_cylinder"));
    const std::vector<std::string> viscous{"floor", "cylinder"};

    // 0. One sizing field for every stage.
    const SSM::Sizing_field<K> field = SSM::make_sizing_field(brep, viscous);
    // 1. The surface mesh of every patch (on CAD input, snapped onto the exact surfaces).
    SSM::Classified_surface_mesh<K> surface =
      SSM::mesh_surface(brep, P::sizing_field(field).viscous_patches(viscous));
    SSM::snap_to_exact_geometry(brep, surface);
    // 2. The layers: quasinormals, thickness, columns of prisms.
    SSM::Layer_stack<K> stack =
      SSM::inflate_layers(brep, surface, viscous, P::sizing_field(field).number_of_layers(6).growth_ratio(1.25));
    // 3. The exact checks; invalid cells are removed, their columns collapsed.
    const SSM::Prism_layer_report layers = SSM::remove_invalid_prisms(stack, brep, surface);
    // 4. The patches that are not inflated, re-triangulated along the layers.
    const SSM::Patch_triangles patches = SSM::retriangulate_patches(brep, surface, viscous, stack, layers);
    // 5. The front of the region to fill, then the fill.
    const auto front = SSM::interior_front(stack, patches, surface.patch_names());
    CGAL::Hybrid_mesh_3<K> mesh = std::move(stack.mesh);
    SSM::fill_with_tetrahedra(mesh, front, P::sizing_field(field));
    // 6. The boundary: the layers' tops are inside now, the patches' triangles take their place.
    SSM::replace_layer_tops(mesh, stack.top_patch, patches);
    // 7. The exact check.
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    std::cout << mesh.prisms().size() << " prisms, " << mesh.pyramids().size() << " pyramids, "
              << mesh.tetrahedra().size() << " tetrahedra; " << layers.total().faces_with_all_layers << " of "
              << layers.total().wall_faces << " wall faces with all their layers; valid: " << std::boolalpha
              << report.valid() << "\n";

    // The same parameters in one call give the same mesh.
    const SSM::Semistructured_mesh_result<K> whole = CGAL::make_semistructured_mesh_3(
      brep, P::viscous_patches(viscous).number_of_layers(6).growth_ratio(1.25));
    const bool same = whole.mesh.points() == mesh.points() && whole.mesh.prisms() == mesh.prisms() &&
                      whole.mesh.pyramids() == mesh.pyramids() && whole.mesh.tetrahedra() == mesh.tetrahedra() &&
                      whole.mesh.boundary_triangles() == mesh.boundary_triangles() &&
                      whole.mesh.boundary_quadrilaterals() == mesh.boundary_quadrilaterals() &&
                      whole.mesh.patch_names() == mesh.patch_names();
    std::cout << "the same mesh as make_semistructured_mesh_3(): " << (same ? "yes" : "no") << "\n";
    SSM::IO::write_mesh(output, mesh);
    std::cout << "wrote " << output << "\n";
    return report.valid() && same ? 0 : 1;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
