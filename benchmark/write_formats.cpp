// Write times and file sizes of every output format on one hybrid mesh (a
// box of prism layers under tetrahedra, make_layered_box_mesh), and the time
// meshio (an independent reader) takes to read the VTU files back.
//
//   write_formats [N] [OUT_DIR]   (N cells along each side, 60 by default: about 2M cells)
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
namespace SIO = CGAL::Semistructured_mesh_3::IO;

namespace {

double seconds_of(const std::function<void()>& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uintmax_t size_of(const std::string& path)
{
  std::error_code e;
  if(std::filesystem::is_directory(path)) {
    std::uintmax_t total = 0;
    for(const auto& entry : std::filesystem::recursive_directory_iterator(path))
      if(entry.is_regular_file())
        total += entry.file_size();
    return total;
  }
  return std::filesystem::file_size(path, e);
}

} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 60;
  const std::string dir = argc > 2 ? argv[2] : ".";
  SSM::Layered_box_options o;
  o.cells_x = o.cells_y = o.cells_z = n;
  o.layers = 10;
  auto mesh = SSM::make_layered_box_mesh(o);
  // turned about z by 0.3 rad: coordinates with all their digits, as in a real mesh (a grid's round values
  // would flatter the text formats)
  const double c = std::cos(0.3), s = std::sin(0.3);
  for(auto& p : mesh.points())
    p = decltype(mesh)::Point_3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  std::cout << "mesh: " << mesh.number_of_cells() << " cells (" << mesh.prisms().size() << " prisms, "
            << mesh.tetrahedra().size() << " tetrahedra), " << mesh.number_of_boundary_faces() << " boundary faces, "
            << mesh.number_of_vertices() << " vertices\n";
  struct Format
  {
    std::string name, file;
    std::function<void(const std::string&)> write;
  };
  std::vector<Format> formats{
    {"VTU ascii", dir + "/formats_ascii.vtu",
     [&](const std::string& f) { SIO::write_VTU(f, mesh, {}, {}, SIO::VTU_encoding::ascii); }},
    {"VTU binary", dir + "/formats_binary.vtu",
     [&](const std::string& f) { SIO::write_VTU(f, mesh, {}, {}, SIO::VTU_encoding::binary); }},
#ifdef CGAL_SSM3_USE_ZLIB
    {"VTU compressed", dir + "/formats_compressed.vtu",
     [&](const std::string& f) { SIO::write_VTU(f, mesh, {}, {}, SIO::VTU_encoding::compressed); }},
#endif
    {"MSH 4.1", dir + "/formats.msh", [&](const std::string& f) { SIO::write_gmsh(f, mesh); }},
    {"SU2", dir + "/formats.su2", [&](const std::string& f) { SIO::write_SU2(f, mesh); }},
    {"OpenFOAM", dir + "/formats_foam", [&](const std::string& f) { SIO::write_OpenFOAM(f, mesh); }},
  };
#ifdef CGAL_SSM3_USE_CGNS
  formats.push_back({"CGNS", dir + "/formats.cgns", [&](const std::string& f) { SIO::write_CGNS(f, mesh); }});
#endif
  std::cout << std::left << std::setw(16) << "format" << std::right << std::setw(12) << "write (s)" << std::setw(12)
            << "size (MB)" << std::setw(18) << "meshio read (s)" << "\n";
  for(const Format& format : formats) {
    const double write = seconds_of([&] { format.write(format.file); });
    std::string read = "-";
    if(format.file.size() > 4 && format.file.substr(format.file.size() - 4) == ".vtu") {
      const std::string command = "/usr/bin/python3 -c \"import meshio,time; t=time.time(); meshio.read('" +
                                  format.file + "'); print('%.2f' % (time.time()-t))\"";
      if(FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[256] = {0};
        if(std::fgets(buffer, sizeof buffer, pipe))
          read = std::string(buffer).substr(0, std::string(buffer).find('\n'));
        pclose(pipe);
      }
    }
    std::cout << std::left << std::setw(16) << format.name << std::right << std::setw(12) << std::fixed
              << std::setprecision(2) << write << std::setw(12) << std::setprecision(1)
              << double(size_of(format.file)) / 1e6 << std::setw(18) << read << "\n";
  }
  return 0;
}
