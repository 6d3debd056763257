#include "framework/registry.hpp"

#include "framework/error.hpp"

namespace flotilla {

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

bool Registry::add(BlockType type) {
  const std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("block type '" + name + "' registered twice");
  return true;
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
  std::string out;
  for (const auto& p : params) out += (out.empty() ? "" : ", ") + p.name;
  return out.empty() ? "none" : out;
}

}  // namespace

std::unique_ptr<Block> Registry::make(const std::string& type_name, const Params& params) const {
  const BlockType* type = find(type_name);
  if (type == nullptr) {
    std::string known;
    for (const auto& [name, t] : types_) known += (known.empty() ? "" : ", ") + name;
    throw DiagramError(params.where() + ": unknown block type '" + type_name +
                       "' (known types: " + known + "; `flotilla blocks` lists them)");
  }
  for (const auto& [key, value] : params.values().items()) {
    bool known = false;
    for (const auto& p : type->params) known = known || p.name == key;
    if (!known)
      throw DiagramError(params.where() + "/" + key + ": unknown parameter '" + key +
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
