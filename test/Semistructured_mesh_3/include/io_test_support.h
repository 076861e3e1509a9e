// What the mesh-file tests share (test_io, test_cgns): the mixed mesh of every
// cell and face type with its known volume, the folders, the Input_error
// catcher, and the runner of the Python judges under test/.../scripts.
#ifndef SSM3_TEST_IO_TEST_SUPPORT_H
#define SSM3_TEST_IO_TEST_SUPPORT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace io_test {

namespace SSM = CGAL::Semistructured_mesh_3;
using Mesh = CGAL::Hybrid_mesh_3<>;
using Point = Mesh::Point_3;

inline const std::string data_dir = SSM3_TEST_DATA_DIR;
inline const std::string output_dir = SSM3_TEST_OUTPUT_DIR;
inline const std::string scripts_dir = data_dir + "/../scripts";
inline constexpr double cube_side = 0.7;

// The layered box (tetrahedra above prisms) and, beside it, a cube cut into six
// pyramids around its centre: every cell type, both face types, known volume.
inline Mesh make_mixed_mesh()
{
  SSM::Layered_box_options o;
  o.cells_x = 4;
  o.cells_y = 2;
  o.cells_z = 2;
  o.layers = 3;
  Mesh mesh = SSM::make_layered_box_mesh(o);
  const SSM::Patch_id cube = mesh.add_patch("cube");
  std::vector<SSM::Vertex_index> corner(8);
  for(int i = 0; i < 8; ++i)
    corner[std::size_t(i)] = mesh.add_vertex(
        Point(3.1 + cube_side * (i & 1), 0.1 + cube_side * ((i >> 1) & 1), 0.2 + cube_side * ((i >> 2) & 1)));
  const SSM::Vertex_index centre =
      mesh.add_vertex(Point(3.1 + cube_side / 2, 0.1 + cube_side / 2, 0.2 + cube_side / 2));
  // The six sides, each counterclockwise seen from outside (corner i has bits x, y, z).
  const int sides[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}};
  for(const auto& s : sides) {
    auto c = [&](int k) { return corner[std::size_t(s[k])]; };
    mesh.add_pyramid(c(0), c(3), c(2), c(1), centre); // base counterclockwise seen from the apex
    mesh.add_boundary_quadrilateral(c(0), c(1), c(2), c(3), cube);
  }
  return mesh;
}

inline double domain_volume()
{
  return 2.0 * 1.0 * 1.0 + cube_side * cube_side * cube_side;
}

inline std::string file_contents(const std::string& filename)
{
  std::ifstream is(filename, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

// The message of the Input_error that `f` throws ("" and a test failure if none).
template <class F> std::string input_error_of(F f)
{
  try {
    f();
  } catch(const SSM::Input_error& e) {
    return e.what();
  } catch(const std::exception& e) {
    ADD_FAILURE() << "not an Input_error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception";
  return "";
}

// ---- outside tools ------------------------------------------------------------

struct Script_output
{
  int exit_code = -1;
  std::vector<std::vector<std::string>> lines; // whitespace-separated words
  std::string text;
};

// Runs the Python helper `script` with `arguments`; the caller skips on exit code 3 (module missing).
inline Script_output run_script(const std::string& script, const std::string& arguments, const std::string& log_name)
{
  Script_output out;
  const std::string log = output_dir + "/io_" + log_name + ".log";
  const std::string command =
      std::string(SSM3_PYTHON) + " \"" + scripts_dir + "/" + script + "\" " + arguments + " > \"" + log + "\" 2>&1";
  const int status = std::system(command.c_str());
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  out.text = file_contents(log);
  std::istringstream lines(out.text);
  std::string line;
  while(std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    std::string word;
    while(words >> word)
      w.push_back(word);
    if(!w.empty())
      out.lines.push_back(w);
  }
  return out;
}

#define SKIP_WITHOUT_PYTHON()                                                                                          \
  if(std::string(SSM3_PYTHON).empty())                                                                                 \
  GTEST_SKIP() << "no python3 found at configure time: outside readers not run"

#define RUN_OR_SKIP(result, script, arguments, log)                                                                    \
  const Script_output result = run_script(script, arguments, log);                                                     \
  if(result.exit_code == 3)                                                                                            \
    GTEST_SKIP() << script << ": " << result.text;                                                                     \
  ASSERT_EQ(result.exit_code, 0) << script << " " << arguments << " failed:\n" << result.text

// "key a b value" lines -> map "a b" -> value (the last word).
inline std::map<std::string, std::string> facts(const Script_output& out, const std::string& key)
{
  std::map<std::string, std::string> map;
  for(const auto& w : out.lines)
    if(w.size() >= 2 && w[0] == key) {
      std::string middle;
      for(std::size_t i = 1; i + 1 < w.size(); ++i)
        middle += (i > 1 ? " " : "") + w[i];
      map[middle] = w.back();
    }
  return map;
}

inline std::string count_of(const std::map<std::string, std::string>& counts, const std::string& type)
{
  const auto it = counts.find(type);
  return it == counts.end() ? "0" : it->second;
}

// The boundary faces of `faces` as (vertices, patch name), for comparing meshes.
template <class Faces>
inline std::multiset<std::pair<std::vector<SSM::Vertex_index>, std::string>> face_set(const Mesh& mesh, const Faces& faces)
{
  std::multiset<std::pair<std::vector<SSM::Vertex_index>, std::string>> set;
  for(const auto& f : faces)
    set.insert({std::vector<SSM::Vertex_index>(f.vertices.begin(), f.vertices.end()), mesh.patch_name(f.patch)});
  return set;
}

} // namespace io_test

#endif // SSM3_TEST_IO_TEST_SUPPORT_H
