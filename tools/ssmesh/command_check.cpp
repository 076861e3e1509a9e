// ssmesh check: exact validity check and quality report of a mesh file.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>

namespace ssmesh {

int run_check(const std::vector<std::string>& args)
{
  (void)args;
  throw CGAL::Semistructured_mesh_3::Input_error("check: not available yet");
}

} // namespace ssmesh
