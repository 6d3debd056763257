#pragma once
// Writing a plugin: a shared library of block types of one's own, built against an
// installed Flotilla (find_package(Flotilla), target Flotilla::engine) and loaded by a
// diagram's "plugins" list, by `flotilla --plugin FILE` or from FLOTILLA_PLUGIN_PATH
// (docs/extending.md). Its source defines the blocks as any built-in block is defined
// (framework/engine/block.hpp) and registers them in one entry point:
//
//   #include "framework/engine/plugin.hpp"
//
//   FLOTILLA_PLUGIN(registrar) {
//     registrar.add({.name = "NomotoShip", .category = "marine", .summary = "...",
//                    .params = {...}, .inputs = {...}, .outputs = {...},
//                    .make = [](const flotilla::Params& p) { return ...; }});
//   }
//
// FLOTILLA_PLUGIN defines the three C functions the loader looks for: the plugin ABI
// version and the Flotilla version the plugin was compiled against (checked before
// anything else of the plugin runs; a plugin built against another ABI is refused with
// both versions named), and the entry point that adds the types. They are added all or
// none: a type name that is built in or another plugin's is refused.
#include <vector>

#include "framework/engine/registry.hpp"
#include "framework/engine/version.hpp"

namespace flotilla {

// What a plugin's entry point adds its block types to.
class PluginRegistrar {
 public:
  explicit PluginRegistrar(std::vector<BlockType>& types) : types_(types) {}
  void add(BlockType type);

 private:
  std::vector<BlockType>& types_;
};

}  // namespace flotilla

#define FLOTILLA_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define FLOTILLA_PLUGIN(registrar)                                                       \
  FLOTILLA_PLUGIN_EXPORT unsigned flotilla_plugin_abi_version() {                        \
    return FLOTILLA_PLUGIN_ABI_VERSION;                                                  \
  }                                                                                      \
  FLOTILLA_PLUGIN_EXPORT const char* flotilla_plugin_flotilla_version() {                \
    return FLOTILLA_VERSION;                                                             \
  }                                                                                      \
  static void flotilla_plugin_add_types(::flotilla::PluginRegistrar&);                   \
  FLOTILLA_PLUGIN_EXPORT void flotilla_plugin_register(::flotilla::PluginRegistrar& r) { \
    flotilla_plugin_add_types(r);                                                        \
  }                                                                                      \
  static void flotilla_plugin_add_types(::flotilla::PluginRegistrar& registrar)
