// How messages name the variant choices and parameter values given to the loader
// (LoadOptions::style): the command line's options or the Python API's keywords.
#include <string>

#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

std::string variant_override_text(OverrideStyle style, const std::string& name,
                                  const std::string& choice) {
  if (style == OverrideStyle::kPython) return "variants={'" + name + "': '" + choice + "'}";
  return "--variant " + name + "=" + choice;
}

std::string parameter_override_text(OverrideStyle style, const std::string& name) {
  if (style == OverrideStyle::kPython) return "params={'" + name + "': ...}";
  return "--param " + name;
}

}  // namespace flotilla
