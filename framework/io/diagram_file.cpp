#include "framework/io/diagram_file.hpp"

#include "framework/io/json_file.hpp"
#include "framework/io/json_shape.hpp"

namespace flotilla {

void check_diagram_keys(const Json& root, const std::string& file) {
  check_object(root, SourceLocation{file, ""}, "a diagram object with \"blocks\"",
               {"$schema", "name", "description", "parameters", "blocks", "connections", "variants",
                "log", "solver", "metrics", "figures", "plugins", "conditions", "comment"});
}

Json read_diagram_file(const std::string& file, const SourceLocation* included_at) {
  Json root;
  try {
    root = read_json_file(file, included_at == nullptr ? "diagram" : "subsystem file");
  } catch (const DiagramError& e) {
    if (included_at == nullptr) throw;
    throw DiagramError(*included_at / "/subsystem", e.what());
  }
  check_diagram_keys(root, file);
  return root;
}

}  // namespace flotilla
