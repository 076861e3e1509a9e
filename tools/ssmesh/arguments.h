// The one reader of the ssmesh commands' arguments: options with their
// values, the positional argument, and the errors worded alike.
#ifndef SSMESH_ARGUMENTS_H
#define SSMESH_ARGUMENTS_H

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <string>
#include <vector>

namespace ssmesh {

/// The one reader of a command's arguments. An argument that starts with '-'
/// goes to `option(name, i, value_of)`, which takes its value with
/// `value_of(i)` (a missing value is an error naming the option) and returns
/// false for a name it does not know (an error naming it, with `usage`). Any
/// other argument is the command's positional one, stored in `*positional`
/// (one at most, `what` names it in the error); a command that takes none
/// passes nullptr.
template <class Option>
void read_arguments(const std::vector<std::string>& args, const std::string& usage, std::string* positional,
                    const char* what, Option&& option)
{
  using CGAL::Semistructured_mesh_3::Input_error;
  const auto value_of = [&](std::size_t& i) -> const std::string& {
    if(i + 1 >= args.size())
      throw Input_error("option " + args[i] + " needs a value (" + usage + ")");
    return args[++i];
  };
  for(std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if(!a.empty() && a[0] == '-') {
      if(!option(a, i, value_of))
        throw Input_error("unknown option '" + a + "' (" + usage + ")");
    } else if(positional == nullptr)
      throw Input_error("unexpected argument '" + a + "' (" + usage + ")");
    else if(positional->empty())
      *positional = a;
    else
      throw Input_error(std::string("more than one ") + what + " given: '" + *positional + "' and '" + a + "'");
  }
}

} // namespace ssmesh

#endif // SSMESH_ARGUMENTS_H
