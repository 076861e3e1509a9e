// Option parsing shared by the ssmesh commands: numbers, per-patch sizes, and
// the built-in sizing of a gallery case.
#ifndef SSMESH_OPTIONS_H
#define SSMESH_OPTIONS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace ssmesh {

/// The finite number `text` is, for `option` (named in the error otherwise).
inline double number(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(value))
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs a number, not '" + text + "'");
  return value;
}

/// The positive finite number `text` is, for `option`.
inline double positive_number(const std::string& option, const std::string& text)
{
  const double value = number(option, text);
  if(!(value > 0))
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs a positive number, not '" + text +
                                                   "'");
  return value;
}

/// The patch name and size of `NAME=SIZE`, the value of `--patch-size`.
inline std::pair<std::string, double> parse_patch_size(const std::string& spec)
{
  const std::size_t eq = spec.find('=');
  if(eq == std::string::npos || eq == 0)
    throw CGAL::Semistructured_mesh_3::Input_error("option --patch-size needs NAME=SIZE, not '" + spec + "'");
  return {spec.substr(0, eq), positive_number("--patch-size " + spec.substr(0, eq), spec.substr(eq + 1))};
}

/// The gallery case an input names (`gallery:NAME` or `gallery:NAME?p=v...`),
/// with the patch names of that specification (merged by kind with
/// `merged=1`), or none for a file.
inline std::optional<CGAL::Semistructured_mesh_3::Gallery_case> gallery_case_of(const std::string& input)
{
  if(input.rfind("gallery:", 0) != 0)
    return std::nullopt;
  return CGAL::Semistructured_mesh_3::gallery_case_of_spec(input);
}

/// The sizes to mesh with: the user's, else the gallery case's own (a patch
/// size of the user's replaces the case's for that patch only).
inline void apply_gallery_sizing(const std::optional<CGAL::Semistructured_mesh_3::Gallery_case>& gallery,
                                 double& size, std::map<std::string, double>& patch_sizes)
{
  if(!gallery)
    return;
  if(size == 0)
    size = gallery->edge_length;
  for(const auto& [name, length] : gallery->patch_edge_lengths)
    patch_sizes.emplace(name, length); // keeps the user's
}

} // namespace ssmesh

#endif
