#pragma once
// Loading plugins (shared libraries of block types, framework/engine/plugin.hpp) into
// Registry::global().
#include <string>
#include <vector>

namespace flotilla {

struct LoadedPlugin {
  std::string path;              // canonical: the origin of its types in the registry
  std::string flotilla_version;  // the Flotilla it was built against
  std::vector<std::string> types;
};

// Loads the plugin file at `path`, once per file (loading it again returns the first
// load). Throws DiagramError (without a location: the caller adds where the plugin was
// named) when the path does not exist or is not a regular file, the file cannot be opened
// as a shared library (the loader's reason), it is no Flotilla plugin (it lacks
// FLOTILLA_PLUGIN's functions), it was built against another plugin ABI (both versions
// named), its entry point fails, or one of its type names is already a type. The library
// stays loaded until the process ends: its blocks' code lives there.
const LoadedPlugin& load_plugin(const std::string& path);

// The plugins loaded so far, in the order they were.
std::vector<LoadedPlugin> loaded_plugins();

// The file of plugin `name` as named from `folder` (a diagram's folder; "" for the command
// line): there, else in FLOTILLA_PLUGIN_PATH (framework/engine/search_path.hpp). Throws
// DiagramError saying where it looked when it is nowhere.
std::string find_plugin(const std::string& name, const std::string& folder);

}  // namespace flotilla
