#pragma once
// The block registry: every block type by name, with the documentation of its
// parameters and ports (what `flotilla blocks` prints) and a factory that makes
// the block from its parameters.
//
// A block family registers its types from its own .cpp file:
//
//   FLOTILLA_REGISTER_BLOCK(gain, {
//       .name = "Gain", .category = "math", .summary = "y = K u",
//       .params = {{"gain", "number | matrix", "", "the gain K"}},
//       .inputs = {{"u", "n", "input"}}, .outputs = {{"y", "rows of K", "K u"}},
//       .make = [](const Params& p) { return std::make_unique<Gain>(p.matrix("gain")); }});
//
// The built-in blocks are one shared library whose registrations run when it is loaded
// (blocks/builtin_blocks.hpp). A plugin's types are added by the plugin loader
// (framework/engine/plugins.hpp), all of a plugin's or none, with their origin.
//
// Inport and Outport, the ports of a subsystem file, are registered here (category
// "subsystem") for their documentation and as known type names; the diagram loader makes
// them ports of the builder, and Registry::make refuses them.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/engine/block.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

struct ParamDoc {
  std::string name;
  std::string type;           // "number", "vector", "matrix", "integer", "string", ...
  std::string default_value;  // empty: the parameter is required
  std::string doc;
};

struct PortDoc {
  std::string name;
  std::string width;  // a number or how it follows from the parameters
  std::string doc;
};

struct BlockType {
  std::string name;
  std::string category;
  std::string summary;
  std::vector<ParamDoc> params;
  std::vector<PortDoc> inputs;
  std::vector<PortDoc> outputs;
  std::function<std::unique_ptr<Block>(const Params&)> make;
};

class Registry {
 public:
  static Registry& global();

  // Adds a built-in type (a static registration). Throws std::logic_error for a name
  // registered twice. While a plugin is being opened (capture_registrations), a plugin's
  // own static registrations are collected for the plugin loader instead.
  bool add(BlockType type);
  // Adds the types of the plugin at `plugin_file`, all of them or, when one's name is
  // already a type (built in or another plugin's) or appears twice, none: throws
  // DiagramError naming the type and where the existing one comes from.
  void add_plugin_types(std::vector<BlockType> types, const std::string& plugin_file);
  // Sends add()'s registrations to `sink` until called again with nullptr.
  void capture_registrations(std::vector<BlockType>* sink) { capture_ = sink; }
  const BlockType* find(const std::string& name) const;
  // Where type `name` comes from: "" for a built-in type, else its plugin file's path.
  std::string origin(const std::string& name) const;
  std::vector<const BlockType*> all() const;  // sorted by name

  // Makes a block of `type` from `params`. Throws DiagramError for an unknown type, an
  // unknown parameter (naming those the type takes) or a bad value (naming its path).
  std::unique_ptr<Block> make(const std::string& type, const Params& params) const;

  // "unknown block type 'X' (known types: ...; `flotilla blocks` lists them)".
  std::string unknown_type_message(const std::string& type_name) const;

 private:
  std::map<std::string, BlockType> types_;
  std::map<std::string, std::string> origins_;  // the plugins' types: name -> plugin file
  std::vector<BlockType>* capture_ = nullptr;
};

}  // namespace flotilla

#define FLOTILLA_REGISTER_BLOCK(ident, ...)                                  \
  namespace {                                                                \
  const bool ident##_registered =                                            \
      ::flotilla::Registry::global().add(::flotilla::BlockType __VA_ARGS__); \
  }
