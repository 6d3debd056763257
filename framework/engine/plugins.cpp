#include "framework/engine/plugins.hpp"

#include <dlfcn.h>

#include <cstring>
#include <deque>
#include <filesystem>
#include <system_error>

#include "framework/engine/error.hpp"
#include "framework/engine/plugin.hpp"
#include "framework/engine/registry.hpp"
#include "framework/engine/search_path.hpp"
#include "framework/engine/user_files.hpp"
#include "framework/engine/version.hpp"

namespace flotilla {

namespace fs = std::filesystem;

void PluginRegistrar::add(BlockType type) {
  types_.push_back(std::move(type));
}

namespace {

using AbiVersionFunction = unsigned (*)();
using VersionFunction = const char* (*)();
using RegisterFunction = void (*)(PluginRegistrar&);

// Never shrinks: a reference returned by load_plugin stays valid.
std::deque<LoadedPlugin>& plugins() {
  static std::deque<LoadedPlugin> loaded;
  return loaded;
}

std::string named(const std::string& path) {
  return "plugin '" + shown(path) + "'";
}

void check_plugin_file(const std::string& path) {
  if (const std::string problem = regular_file_problem(path); !problem.empty())
    throw DiagramError(named(path) + " " + problem + " (expected a shared library)");
}

// The symbol's address, or nullptr.
template <class Function>
Function symbol(void* handle, const char* name) {
  return reinterpret_cast<Function>(dlsym(handle, name));
}

// A version string from the plugin, bounded (a plugin's bytes are not trusted for a
// message).
std::string version_text(VersionFunction version) {
  const char* text = version != nullptr ? version() : nullptr;
  if (text == nullptr) return "an unknown version";
  return shown(std::string(text, strnlen(text, 64)));
}

// Opens the library, its own static registrations (FLOTILLA_REGISTER_BLOCK in a plugin)
// collected in `captured` rather than added.
void* open_library(const std::string& path, const std::string& canonical,
                   std::vector<BlockType>& captured) {
  Registry::global().capture_registrations(&captured);
  dlerror();
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  Registry::global().capture_registrations(nullptr);
  if (handle == nullptr) {
    const char* reason = dlerror();
    throw DiagramError(named(path) + " cannot be opened as a shared library: " +
                       (reason != nullptr ? std::string(reason) : std::string("unknown reason")));
  }
  return handle;
}

}  // namespace

const LoadedPlugin& load_plugin(const std::string& path) {
  check_plugin_file(path);
  const std::string canonical = fs::canonical(path).string();
  for (const LoadedPlugin& p : plugins())
    if (p.path == canonical) return p;
  std::vector<BlockType> types;
  void* handle = open_library(path, canonical, types);
  const auto abi = symbol<AbiVersionFunction>(handle, "flotilla_plugin_abi_version");
  const auto version = symbol<VersionFunction>(handle, "flotilla_plugin_flotilla_version");
  const auto entry = symbol<RegisterFunction>(handle, "flotilla_plugin_register");
  if (abi == nullptr || entry == nullptr) {
    types.clear();  // before the code that made them is unloaded
    dlclose(handle);
    throw DiagramError(named(path) +
                       " is not a Flotilla plugin: it does not export flotilla_plugin_abi_version "
                       "and flotilla_plugin_register (FLOTILLA_PLUGIN, "
                       "framework/engine/plugin.hpp, defines them)");
  }
  // The library stays open from here on: a refused plugin's code may have run.
  if (abi() != FLOTILLA_PLUGIN_ABI_VERSION)
    throw DiagramError(named(path) + " was built against Flotilla " + version_text(version) +
                       " (plugin ABI " + std::to_string(abi()) + "); this flotilla is " +
                       kFlotillaVersion + " (plugin ABI " +
                       std::to_string(FLOTILLA_PLUGIN_ABI_VERSION) +
                       "): rebuild the plugin against this Flotilla");
  PluginRegistrar registrar(types);
  try {
    entry(registrar);
  } catch (const std::exception& e) {
    throw DiagramError(named(path) + ": its entry point failed: " + e.what());
  }
  std::vector<std::string> names;
  for (const auto& t : types) names.push_back(t.name);
  Registry::global().add_plugin_types(std::move(types), canonical);
  plugins().push_back({canonical, version_text(version), std::move(names)});
  return plugins().back();
}

std::vector<LoadedPlugin> loaded_plugins() {
  return {plugins().begin(), plugins().end()};
}

std::string find_plugin(const std::string& name, const std::string& folder) {
  if (name.empty()) throw DiagramError("an empty plugin file name");
  const SearchResult found = find_on_search_path(name, folder, kPluginPathVariable);
  if (!found.found) throw DiagramError(named(name) + " not found: looked " + found.looked_in);
  return found.path;
}

}  // namespace flotilla
