// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a gallery specification, `[gallery:]NAME[?p1=v1&p2=v2...]`, into the
// case it names and the value of every parameter of that case (the given ones
// checked against their range, the others at their default). Every fault is an
// `Input_error` naming the specification, the parameter and what is accepted.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PARSE_GALLERY_SPEC_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PARSE_GALLERY_SPEC_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// The parameters of one gallery case, as a specification set them.
class Parameter_values
{
public:
  Parameter_values(const Gallery_case& gallery_case, std::string spec)
    : case_(&gallery_case), spec_(std::move(spec))
  {
    for(const Gallery_parameter& p : gallery_case.parameters)
      values_[p.name] = p.default_value;
  }

  const Gallery_case& gallery_case() const { return *case_; }
  const std::string& spec() const { return spec_; }

  /// The value of parameter `name` (its default when not given).
  double operator[](const std::string& name) const
  {
    const auto found = values_.find(name);
    if(found == values_.end())
      throw Error("gallery case " + case_->name + ": no parameter '" + name + "' (internal error)");
    return found->second;
  }

  /// Whether the specification gave parameter `name` explicitly.
  bool given(const std::string& name) const { return given_.count(name) != 0; }

  /// The value of a whole-number parameter; a fractional value is an `Input_error`.
  int integer(const std::string& name) const
  {
    const double value = (*this)[name];
    if(value != std::floor(value))
      throw Input_error("gallery specification '" + spec_ + "': parameter '" + name +
                        "' must be a whole number (got " + format(value) + ")");
    return int(value);
  }

  void set(const std::string& name, double value)
  {
    values_[name] = value;
    given_.insert(name);
  }

  static std::string format(double value)
  {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
  }

private:
  const Gallery_case* case_;
  std::string spec_;
  std::map<std::string, double> values_;
  std::set<std::string> given_;
};

inline std::string list_case_names(const std::vector<Gallery_case>& cases)
{
  std::string names;
  for(const Gallery_case& c : cases)
    names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

inline std::string list_parameters(const Gallery_case& gallery_case)
{
  std::string list;
  for(const Gallery_parameter& p : gallery_case.parameters)
    list += (list.empty() ? "" : ", ") + p.name + " in [" + Parameter_values::format(p.min_value) + ", " +
            Parameter_values::format(p.max_value) + "]";
  return list;
}

/// Splits `spec` into a case of `cases` and its parameter values.
inline Parameter_values parse_gallery_spec(const std::string& spec, const std::vector<Gallery_case>& cases)
{
  std::string rest = spec;
  const std::string prefix = "gallery:";
  if(rest.compare(0, prefix.size(), prefix) == 0)
    rest = rest.substr(prefix.size());
  const std::size_t question = rest.find('?');
  const std::string name = rest.substr(0, question);

  const Gallery_case* found = nullptr;
  for(const Gallery_case& c : cases)
    if(c.name == name)
      found = &c;
  if(found == nullptr)
    throw Input_error("gallery specification '" + spec + "': unknown case '" + name +
                      "' (the cases are: " + list_case_names(cases) + ")");

  Parameter_values values(*found, spec);
  if(question == std::string::npos)
    return values;

  const std::string query = rest.substr(question + 1);
  std::size_t begin = 0;
  while(begin <= query.size()) {
    std::size_t end = query.find('&', begin);
    if(end == std::string::npos)
      end = query.size();
    const std::string assignment = query.substr(begin, end - begin);
    begin = end + 1;
    const std::size_t equal = assignment.find('=');
    if(assignment.empty() || equal == std::string::npos || equal == 0)
      throw Input_error("gallery specification '" + spec + "': '" + assignment +
                        "' is not of the form parameter=value (parameters of " + name + ": " +
                        list_parameters(*found) + ")");
    const std::string key = assignment.substr(0, equal);
    const std::string text = assignment.substr(equal + 1);

    const Gallery_parameter* parameter = nullptr;
    for(const Gallery_parameter& p : found->parameters)
      if(p.name == key)
        parameter = &p;
    if(parameter == nullptr)
      throw Input_error("gallery specification '" + spec + "': case " + name + " has no parameter '" + key +
                        "' (its parameters: " + list_parameters(*found) + ")");
    if(values.given(key))
      throw Input_error("gallery specification '" + spec + "': parameter '" + key + "' is given twice");

    errno = 0;
    char* parsed_end = nullptr;
    const double value = text.empty() ? 0. : std::strtod(text.c_str(), &parsed_end);
    if(text.empty() || parsed_end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
      throw Input_error("gallery specification '" + spec + "': the value '" + text + "' of parameter '" + key +
                        "' is not a finite number");
    if(!(value >= parameter->min_value && value <= parameter->max_value))
      throw Input_error("gallery specification '" + spec + "': parameter '" + key + "' = " + text +
                        " is out of its range [" + Parameter_values::format(parameter->min_value) + ", " +
                        Parameter_values::format(parameter->max_value) + "]");
    values.set(key, value);
    if(end == query.size())
      break;
  }
  return values;
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PARSE_GALLERY_SPEC_H
