#pragma once
// Search paths: where a file named by a relative name is looked for.
//
//   FLOTILLA_PATH         subsystem files, $include files and the diagram a command names
//   FLOTILLA_PLUGIN_PATH  plugins (a diagram's "plugins", --plugin)
//
// A relative name is looked for first where it is named from (the folder of the file that
// names it; the working folder for the command line), then in each folder of the
// variable, in order (folders separated by ':', empty entries skipped). An absolute name
// is never searched. So a library of subsystems or plugins can live outside a project.
#include <string>
#include <vector>

namespace flotilla {

inline constexpr const char* kDiagramPathVariable = "FLOTILLA_PATH";
inline constexpr const char* kPluginPathVariable = "FLOTILLA_PLUGIN_PATH";

// The folders of the search path `variable` (none when it is unset or empty).
std::vector<std::string> search_path_folders(const char* variable);

struct SearchResult {
  // Where `name` is: the first place that holds it or, when none does, `folder`/`name`
  // (so that reading it reports what is wrong there).
  std::string path;
  bool found = false;
  // When not found: where it was looked for ("next to diagrams/a.json, then in
  // FLOTILLA_PATH: /lib/a, /lib/b"), for a message.
  std::string looked_in;
};

// `name` as named from `folder` ("" for the working folder), searched as above.
SearchResult find_on_search_path(const std::string& name, const std::string& folder,
                                 const char* variable);

}  // namespace flotilla
