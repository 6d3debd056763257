#include "framework/engine/registry.hpp"

#include <set>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

// Inport and Outport are ports of a subsystem file, not blocks: the diagram loader makes
// them builder ports (DiagramBuilder::add_port). They are registered for their
// documentation and so that their names are known types.
BlockType port_type(bool input) {
  BlockType t;
  t.name = input ? "Inport" : "Outport";
  t.category = "subsystem";
  t.summary =
      input ? "exports an input of a subsystem file" : "exports an output of a subsystem file";
  t.params = {{"width", "integer", "1", "the width of the signal"}};
  if (input)
    t.outputs = {{"y", "width", "the signal that drives the subsystem's input"}};
  else
    t.inputs = {{"u", "width", "the signal that the subsystem outputs"}};
  const std::string name = t.name;
  t.make = [name](const Params& p) -> std::unique_ptr<Block> {
    throw DiagramError(p.where() + ": " + name +
                       " is a port of a subsystem file; only the diagram loader makes it");
  };
  return t;
}

}  // namespace

Registry& Registry::global() {
  static Registry registry = [] {
    Registry r;
    r.add(port_type(true));
    r.add(port_type(false));
    return r;
  }();
  return registry;
}

bool Registry::add(BlockType type) {
  if (capture_ != nullptr) {
    capture_->push_back(std::move(type));
    return true;
  }
  const std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("block type '" + name + "' registered twice");
  return true;
}

void Registry::add_plugin_types(std::vector<BlockType> types, const std::string& plugin_file) {
  const std::string where = "plugin '" + plugin_file + "'";
  std::set<std::string> seen;
  for (const BlockType& type : types) {
    const std::string& name = type.name;
    if (name.empty()) throw DiagramError(where + " registers a block type with an empty name");
    if (!type.make)
      throw DiagramError(where + " registers block type '" + shown(name) + "' without a factory");
    if (!seen.insert(name).second)
      throw DiagramError(where + " registers block type '" + shown(name) + "' twice");
    if (find(name) != nullptr)
      throw DiagramError(where + " registers block type '" + shown(name) + "', which " +
                         (origin(name).empty()
                              ? std::string("is built in")
                              : "plugin '" + origin(name) + "' registered already") +
                         ": a type name is unique (rename the plugin's type)");
  }
  for (auto& type : types) {
    const std::string name = type.name;
    origins_.emplace(name, plugin_file);
    types_.emplace(name, std::move(type));
  }
}

std::string Registry::origin(const std::string& name) const {
  auto it = origins_.find(name);
  return it == origins_.end() ? std::string() : it->second;
}

const BlockType* Registry::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<const BlockType*> Registry::all() const {
  std::vector<const BlockType*> out;
  for (const auto& [name, type] : types_) out.push_back(&type);
  return out;
}

namespace {

std::string join_names(const std::vector<ParamDoc>& params) {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  return join_or_none(names);
}

}  // namespace

std::string Registry::unknown_type_message(const std::string& type_name) const {
  std::vector<std::string> known;
  for (const auto& [name, t] : types_) known.push_back(name);
  return "unknown block type '" + shown(type_name) + "' (known types: " + join_or_none(known) +
         "; `flotilla blocks` lists them)";
}

std::unique_ptr<Block> Registry::make(const std::string& type_name, const Params& params) const {
  const BlockType* type = find(type_name);
  if (type == nullptr) throw DiagramError(params.where() + ": " + unknown_type_message(type_name));
  for (const auto& [key, value] : params.values().items()) {
    bool known = false;
    for (const auto& p : type->params) known = known || p.name == key;
    if (!known)
      throw DiagramError(params.where() + "/" + key + ": unknown parameter '" + shown(key) +
                         "' for block type " + type_name +
                         " (it takes: " + join_names(type->params) + ")");
  }
  try {
    return type->make(params);
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    // Errors raised by a block constructor do not know the file; add it.
    if (what.rfind(params.where(), 0) == 0) throw;
    throw DiagramError(params.where() + ": " + type_name + ": " + what);
  }
}

}  // namespace flotilla
