// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of read_gmsh(): MSH 2.x and 4.1, ASCII and little-endian binary,
// whichever tool wrote them. The file is read whole into memory and walked by
// a File_cursor, so every malformed byte ends in an Input_error naming the
// file, line, section and problem.
//
// MSH 2 stores an element's physical group and elementary entity in its tags;
// MSH 4.1 stores elements in entity blocks, and the entities' physical groups
// in $Entities. Either way a face's patch is the name of its physical surface,
// or "physical_<tag>" for an unnamed one, or "surface_<entity>" for a face in
// no physical group. Named physical surfaces become patches first, in tag
// order, so that a file we wrote reads back with the same patch ids.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_READER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_READER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/File_cursor.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Gmsh_element_types.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/orient_boundary_faces.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// Node tag -> vertex index. Tags 1..n in order (what most writers produce)
/// cost nothing; tags up to a bound announced by the file (MSH 4.1 gives the
/// largest tag) go to a table; any other tag goes to a hash map.
class Gmsh_node_tags
{
public:
  /// Prepares a table for tags up to `largest_tag` if that is not much more than `count`.
  void expect(std::uint64_t count, std::uint64_t largest_tag)
  {
    if(contiguous_ == 0 && others_.empty() && largest_tag <= 4 * count + 1024)
      table_.assign(std::size_t(largest_tag) + 1, none);
  }

  /// False if `tag` was already given.
  bool insert(std::uint64_t tag, Vertex_index v)
  {
    if(table_.empty() && others_.empty() && tag == contiguous_ + 1 && v == contiguous_) {
      ++contiguous_;
      return true;
    }
    if(tag >= 1 && tag <= contiguous_)
      return false;
    if(tag < table_.size()) {
      if(table_[std::size_t(tag)] != none)
        return false;
      table_[std::size_t(tag)] = v;
      return true;
    }
    return others_.emplace(tag, v).second;
  }

  bool find(std::uint64_t tag, Vertex_index& v) const
  {
    if(tag >= 1 && tag <= contiguous_) {
      v = Vertex_index(tag - 1);
      return true;
    }
    if(tag < table_.size() && table_[std::size_t(tag)] != none) {
      v = table_[std::size_t(tag)];
      return true;
    }
    const auto it = others_.find(tag);
    if(it == others_.end())
      return false;
    v = it->second;
    return true;
  }

private:
  static constexpr Vertex_index none = std::numeric_limits<Vertex_index>::max();
  std::uint64_t contiguous_ = 0;
  std::vector<Vertex_index> table_;
  std::unordered_map<std::uint64_t, Vertex_index> others_;
};

template <class GT> class Gmsh_reader
{
public:
  using Mesh = Hybrid_mesh_3<GT>;
  using Point_3 = typename Mesh::Point_3;

  Gmsh_reader(File_cursor& in, Mesh& mesh) : in_(in), mesh_(mesh) {}

  void read()
  {
    read_mesh_format();
    bool nodes_seen = false, elements_seen = false;
    while(!in_.at_end()) {
      in_.set_section("");
      const std::string token(in_.next_token("a section"));
      if(token.size() < 2 || token[0] != '$')
        in_.fail("expected a section name ($Name) but found '" + File_cursor::shortened(token) + "'");
      const std::string name = token.substr(1);
      in_.set_section(token);
      if(name.compare(0, 3, "End") == 0)
        in_.fail(token + " closes no open section");
      else if(name == "MeshFormat")
        in_.fail("a second $MeshFormat section");
      else if(name == "PhysicalNames")
        read_physical_names();
      else if(name == "Entities" && version_ == 4)
        read_entities();
      else if(name == "Nodes") {
        if(nodes_seen)
          in_.fail("a second $Nodes section");
        nodes_seen = true;
        version_ == 4 ? read_nodes_4() : read_nodes_2();
      } else if(name == "Elements") {
        if(!nodes_seen)
          in_.fail("$Elements comes before $Nodes");
        if(elements_seen)
          in_.fail("a second $Elements section");
        elements_seen = true;
        register_named_patches();
        version_ == 4 ? read_elements_4() : read_elements_2();
      } else
        in_.skip_section(name); // $NodeData, $Periodic, $Comments, ...: not ours
    }
    in_.set_section("");
    if(!nodes_seen)
      throw Input_error(in_.source() + ": no $Nodes section");
    if(!elements_seen)
      throw Input_error(in_.source() + ": no $Elements section");
    orient_boundary_faces_outward(mesh_);
  }

private:
  // ---- header ----------------------------------------------------------------

  void read_mesh_format()
  {
    const std::string first(in_.next_token("$MeshFormat"));
    if(first != "$MeshFormat")
      in_.fail("not a Gmsh mesh: expected $MeshFormat at the start but found '" + File_cursor::shortened(first) + "'");
    in_.set_section("$MeshFormat");
    const std::string version(in_.next_token("the format version"));
    if(version == "2" || version == "2.0" || version == "2.1" || version == "2.2")
      version_ = 2;
    else if(version == "4.1")
      version_ = 4;
    else if(version == "4" || version == "4.0")
      in_.fail("MSH 4.0 is not supported; save the file as MSH 4.1 or 2.2");
    else
      in_.fail("unsupported MSH version '" + File_cursor::shortened(version) + "' (2.2 and 4.1 are read)");
    const std::uint64_t file_type = in_.read_unsigned("file type");
    if(file_type > 1)
      in_.fail("file type " + std::to_string(file_type) + " is neither 0 (ASCII) nor 1 (binary)");
    binary_ = file_type == 1;
    const std::uint64_t data_size = in_.read_unsigned("data size");
    if(data_size != 8)
      in_.fail("data size " + std::to_string(data_size) + " is not supported (8-byte doubles and sizes only)");
    if(binary_) {
      in_.end_line_before_binary_data();
      const std::int32_t one = in_.read_binary<std::int32_t>("the endianness marker");
      if(one != 1)
        in_.fail("the binary endianness marker is not 1: a big-endian or corrupt file (only little-endian is read)",
                 true);
    }
    in_.expect("$EndMeshFormat");
  }

  /// In ASCII, fails if the list of `count` `what` ends after `read` of them.
  void check_list_goes_on(std::uint64_t read, std::uint64_t count, const std::string& what)
  {
    if(!binary_ && in_.section_marker_next())
      in_.fail("the section holds " + std::to_string(read) + " " + what + " but announces " + std::to_string(count));
  }

  // ---- names and entities ----------------------------------------------------

  void read_physical_names()
  {
    const std::uint64_t count = in_.read_unsigned("number of physical names");
    for(std::uint64_t i = 0; i < count; ++i) {
      check_list_goes_on(i, count, "physical names");
      const std::int64_t dimension = in_.read_signed("physical dimension");
      const std::int64_t tag = in_.read_signed("physical tag");
      const std::string name = in_.read_quoted("a physical name");
      if(dimension < 0 || dimension > 3)
        in_.fail("physical dimension " + std::to_string(dimension) + " is not 0, 1, 2 or 3");
      physical_names_[{int(dimension), tag}] = name;
    }
    in_.expect("$EndPhysicalNames");
  }

  template <class Size> std::uint64_t size_value(const std::string& what)
  {
    return binary_ ? std::uint64_t(in_.read_binary<Size>(what)) : in_.read_unsigned(what);
  }
  std::int64_t int_value(const std::string& what)
  {
    return binary_ ? std::int64_t(in_.read_binary<std::int32_t>(what)) : in_.read_signed(what);
  }
  double double_value(const std::string& what)
  {
    return binary_ ? in_.read_binary<double>(what) : in_.read_double(what);
  }

  void read_entities()
  {
    if(binary_)
      in_.end_line_before_binary_data();
    std::uint64_t counts[4];
    for(auto& count : counts)
      count = size_value<std::uint64_t>("number of entities");
    for(int dimension = 0; dimension < 4; ++dimension)
      for(std::uint64_t e = 0; e < counts[dimension]; ++e) {
        const std::int64_t tag = int_value("entity tag");
        for(int c = 0; c < (dimension == 0 ? 3 : 6); ++c) // unused; gmsh writes +-1.797693134862316e+308 where unknown
          binary_ ? in_.read_binary<double>("entity bounding box") : in_.read_double("entity bounding box", true);
        const std::uint64_t physicals = size_value<std::uint64_t>("number of physical tags");
        std::int64_t first_physical = 0;
        for(std::uint64_t p = 0; p < physicals; ++p) {
          const std::int64_t physical = int_value("physical tag");
          if(p == 0)
            first_physical = physical < 0 ? -physical : physical;
        }
        if(dimension > 0) {
          const std::uint64_t bounding = size_value<std::uint64_t>("number of bounding entities");
          for(std::uint64_t b = 0; b < bounding; ++b)
            int_value("bounding entity tag");
        }
        if(dimension == 2)
          physical_of_surface_[tag] = first_physical;
      }
    in_.expect("$EndEntities");
  }

  // ---- nodes -------------------------------------------------------------------

  void add_node(std::uint64_t tag, double x, double y, double z)
  {
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      in_.fail("node " + std::to_string(tag) + " has a non-finite coordinate (" + std::to_string(x) + ", " +
                   std::to_string(y) + ", " + std::to_string(z) + ")",
               binary_);
    if(mesh_.number_of_vertices() >= std::size_t(std::numeric_limits<Vertex_index>::max()))
      in_.fail("too many nodes for 32-bit vertex indices", binary_);
    const Vertex_index v = Vertex_index(mesh_.number_of_vertices());
    if(!node_tags_.insert(tag, v))
      in_.fail("node tag " + std::to_string(tag) + " is defined twice", binary_);
    mesh_.add_vertex(Point_3(x, y, z));
  }

  void read_nodes_2()
  {
    const std::uint64_t count = in_.read_unsigned("number of nodes");
    if(binary_)
      in_.end_line_before_binary_data();
    for(std::uint64_t i = 0; i < count; ++i) {
      check_list_goes_on(i, count, "nodes");
      const std::uint64_t tag = binary_ ? std::uint64_t(std::uint32_t(in_.read_binary<std::int32_t>("node tag")))
                                        : in_.read_unsigned("node tag");
      const double x = double_value("x coordinate"), y = double_value("y coordinate"), z = double_value("z coordinate");
      add_node(tag, x, y, z);
    }
    in_.expect("$EndNodes");
  }

  void read_nodes_4()
  {
    if(binary_)
      in_.end_line_before_binary_data();
    const std::uint64_t blocks = size_value<std::uint64_t>("number of node blocks");
    const std::uint64_t count = size_value<std::uint64_t>("number of nodes");
    size_value<std::uint64_t>("smallest node tag");
    const std::uint64_t largest_tag = size_value<std::uint64_t>("largest node tag");
    // The table is sized by the announced tag range only if the rest of the
    // file can hold that many nodes (8 bytes at least each), so that a corrupt
    // header cannot make us allocate more than about twice the file size.
    if(count <= in_.remaining() / 8)
      node_tags_.expect(count, largest_tag);
    std::uint64_t read = 0;
    std::vector<std::uint64_t> tags;
    for(std::uint64_t b = 0; b < blocks; ++b) {
      check_list_goes_on(b, blocks, "node blocks");
      const std::int64_t dimension = int_value("entity dimension");
      int_value("entity tag");
      const std::int64_t parametric = int_value("parametric flag");
      const std::uint64_t in_block = size_value<std::uint64_t>("number of nodes in the block");
      if(dimension < 0 || dimension > 3)
        in_.fail("node block of dimension " + std::to_string(dimension), binary_);
      if(parametric != 0 && parametric != 1)
        in_.fail("parametric flag " + std::to_string(parametric) + " is neither 0 nor 1", binary_);
      if(in_block > count - read)
        in_.fail("the node blocks hold more nodes than the " + std::to_string(count) + " announced", binary_);
      read += in_block;
      // All the tags of a block come first, then all its coordinates.
      tags.clear();
      for(std::uint64_t i = 0; i < in_block; ++i)
        tags.push_back(size_value<std::uint64_t>("node tag"));
      // Parametric nodes carry u (curves), u v (surfaces) or u v w (volumes) after x y z.
      const int parameters = parametric ? int(dimension) : 0;
      for(std::uint64_t i = 0; i < in_block; ++i) {
        const double x = double_value("x coordinate"), y = double_value("y coordinate"),
                     z = double_value("z coordinate");
        for(int p = 0; p < parameters; ++p)
          double_value("parametric coordinate");
        add_node(tags[std::size_t(i)], x, y, z);
      }
    }
    if(read != count)
      in_.fail("the header announces " + std::to_string(count) + " nodes but the blocks hold " + std::to_string(read),
               binary_);
    in_.expect("$EndNodes");
  }

  // ---- elements ------------------------------------------------------------

  void register_named_patches()
  {
    for(const auto& [key, name] : physical_names_)
      if(key.first == 2)
        patch_of_[{key.second, 0}] = mesh_.add_patch(name);
  }

  Patch_id patch(std::int64_t physical, std::int64_t entity)
  {
    // Faces of the same physical group share a patch, whatever their entity.
    const std::pair<std::int64_t, std::int64_t> key{physical, physical != 0 ? 0 : entity};
    const auto found = patch_of_.find(key);
    if(found != patch_of_.end())
      return found->second;
    std::string name;
    if(physical != 0) {
      const auto named = physical_names_.find({2, physical});
      name = named != physical_names_.end() ? named->second : "physical_" + std::to_string(physical);
    } else
      name = "surface_" + std::to_string(entity);
    const Patch_id id = mesh_.add_patch(name);
    patch_of_[key] = id;
    return id;
  }

  const Gmsh_element_type& element_type(std::int64_t code, std::uint64_t element_tag)
  {
    const Gmsh_element_type* type = find_gmsh_element_type(code);
    if(type == nullptr)
      in_.fail("element " + std::to_string(element_tag) + " has the unknown element type " + std::to_string(code),
               binary_);
    if(!type->read && type->dimension >= 2)
      in_.fail("element " + std::to_string(element_tag) + " has element type " + std::to_string(code) + " (" +
                   type->name +
                   "), which is not supported: only linear triangles, quadrangles, tetrahedra, pyramids and prisms "
                   "are read (points and lines are skipped)",
               binary_);
    return *type;
  }

  /// Adds the element of type `type` whose node tags are `nodes[0..n)`.
  void add_element(const Gmsh_element_type& type, std::uint64_t element_tag, const std::uint64_t* nodes,
                   std::int64_t physical, std::int64_t entity)
  {
    if(!type.read)
      return; // a point or a line
    std::array<Vertex_index, 6> v{};
    for(int i = 0; i < type.number_of_nodes; ++i)
      if(!node_tags_.find(nodes[i], v[std::size_t(i)]))
        in_.fail("element " + std::to_string(element_tag) + " uses node " + std::to_string(nodes[i]) +
                     ", which is not in $Nodes",
                 binary_);
    switch(type.code) {
    case 2:
      mesh_.add_boundary_triangle(v[0], v[1], v[2], patch(physical, entity));
      break;
    case 3:
      mesh_.add_boundary_quadrilateral(v[0], v[1], v[2], v[3], patch(physical, entity));
      break;
    case 4:
      mesh_.add_tetrahedron(v[0], v[1], v[2], v[3], Cell_region::interior);
      break;
    case 7:
      mesh_.add_pyramid(v[0], v[1], v[2], v[3], v[4], Cell_region::transition);
      break;
    default: // 6
      mesh_.add_prism({v[0], v[1], v[2], v[3], v[4], v[5]}, Cell_region::boundary_layer, 0);
    }
  }

  void read_elements_2()
  {
    const std::uint64_t count = in_.read_unsigned("number of elements");
    std::uint64_t nodes[max_gmsh_nodes_per_element];
    if(!binary_) {
      for(std::uint64_t i = 0; i < count; ++i) {
        check_list_goes_on(i, count, "elements");
        const std::uint64_t tag = in_.read_unsigned("element tag");
        const Gmsh_element_type& type = element_type(in_.read_signed("element type"), tag);
        const std::uint64_t number_of_tags = in_.read_unsigned("number of element tags");
        std::int64_t physical = 0, entity = 0;
        for(std::uint64_t t = 0; t < number_of_tags; ++t) {
          const std::int64_t value = in_.read_signed("element tag value");
          if(t == 0)
            physical = value < 0 ? -value : value;
          else if(t == 1)
            entity = value;
        }
        for(int n = 0; n < type.number_of_nodes; ++n)
          nodes[n] = in_.read_unsigned("node tag");
        add_element(type, tag, nodes, physical, entity);
      }
    } else {
      in_.end_line_before_binary_data();
      // Blocks of elements of one type: {type, number of elements, number of tags}.
      std::uint64_t read = 0;
      while(read < count) {
        const std::int64_t code = in_.read_binary<std::int32_t>("element type");
        const std::int32_t in_block = in_.read_binary<std::int32_t>("number of elements in the block");
        const std::int32_t number_of_tags = in_.read_binary<std::int32_t>("number of element tags");
        if(in_block < 0 || std::uint64_t(in_block) > count - read)
          in_.fail("an element block holds " + std::to_string(in_block) + " elements, more than the " +
                       std::to_string(count - read) + " left to read",
                   true);
        if(number_of_tags < 0)
          in_.fail("negative number of element tags", true);
        if(in_block == 0)
          in_.fail("an empty element block", true); // no progress: a corrupt file
        read += std::uint64_t(in_block);
        const Gmsh_element_type* type = nullptr;
        for(std::int32_t e = 0; e < in_block; ++e) {
          const std::uint64_t tag = std::uint32_t(in_.read_binary<std::int32_t>("element tag"));
          if(type == nullptr)
            type = &element_type(code, tag);
          std::int64_t physical = 0, entity = 0;
          for(std::int32_t t = 0; t < number_of_tags; ++t) {
            const std::int64_t value = in_.read_binary<std::int32_t>("element tag value");
            if(t == 0)
              physical = value < 0 ? -value : value;
            else if(t == 1)
              entity = value;
          }
          for(int n = 0; n < type->number_of_nodes; ++n)
            nodes[n] = std::uint32_t(in_.read_binary<std::int32_t>("node tag"));
          add_element(*type, tag, nodes, physical, entity);
        }
      }
    }
    in_.expect("$EndElements");
  }

  void read_elements_4()
  {
    if(binary_)
      in_.end_line_before_binary_data();
    const std::uint64_t blocks = size_value<std::uint64_t>("number of element blocks");
    const std::uint64_t count = size_value<std::uint64_t>("number of elements");
    size_value<std::uint64_t>("smallest element tag");
    size_value<std::uint64_t>("largest element tag");
    std::uint64_t read = 0;
    std::uint64_t nodes[max_gmsh_nodes_per_element];
    for(std::uint64_t b = 0; b < blocks; ++b) {
      check_list_goes_on(b, blocks, "element blocks");
      const std::int64_t dimension = int_value("entity dimension");
      const std::int64_t entity = int_value("entity tag");
      const std::int64_t code = int_value("element type");
      const std::uint64_t in_block = size_value<std::uint64_t>("number of elements in the block");
      if(dimension < 0 || dimension > 3)
        in_.fail("element block of dimension " + std::to_string(dimension), binary_);
      if(in_block > count - read)
        in_.fail("the element blocks hold more elements than the " + std::to_string(count) + " announced", binary_);
      read += in_block;
      std::int64_t physical = 0;
      if(dimension == 2) {
        const auto found = physical_of_surface_.find(entity);
        if(found != physical_of_surface_.end())
          physical = found->second;
      }
      const Gmsh_element_type* type = nullptr;
      for(std::uint64_t e = 0; e < in_block; ++e) {
        const std::uint64_t tag = size_value<std::uint64_t>("element tag");
        if(type == nullptr)
          type = &element_type(code, tag);
        for(int n = 0; n < type->number_of_nodes; ++n)
          nodes[n] = size_value<std::uint64_t>("node tag");
        add_element(*type, tag, nodes, physical, entity);
      }
    }
    if(read != count)
      in_.fail("the header announces " + std::to_string(count) + " elements but the blocks hold " +
                   std::to_string(read),
               binary_);
    in_.expect("$EndElements");
  }

  File_cursor& in_;
  Mesh& mesh_;
  int version_ = 4;
  bool binary_ = false;
  std::map<std::pair<int, std::int64_t>, std::string> physical_names_; // (dimension, tag) -> name
  std::unordered_map<std::int64_t, std::int64_t> physical_of_surface_; // 4.1 surface entity -> its first physical
  std::map<std::pair<std::int64_t, std::int64_t>, Patch_id> patch_of_; // (physical, entity if no physical)
  Gmsh_node_tags node_tags_;
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_READER_H
