#include "framework/io/parameter_scope.hpp"

#include <cmath>
#include <filesystem>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/io/expression.hpp"
#include "framework/io/json_file.hpp"
#include "framework/io/json_shape.hpp"

namespace flotilla {

namespace fs = std::filesystem;

std::vector<std::string> declared_parameter_names(const Json& root) {
  std::vector<std::string> out;
  if (root.contains("parameters") && root["parameters"].is_object())
    for (const auto& [k, v] : root["parameters"].items()) out.push_back(k);
  return out;
}

const Json* Scope::declarations(const Json& root, const std::string& file) {
  if (!root.contains("parameters")) return nullptr;
  const Json& declared = root["parameters"];
  if (!declared.is_object())
    throw DiagramError(SourceLocation{file, "/parameters"},
                       "expected an object {name: value}, got " + type_name(declared));
  for (const auto& [name, value] : declared.items())
    if (!is_identifier(name) || name == "pi" || name == "e")
      throw DiagramError(
          SourceLocation{file, "/parameters/" + name},
          "parameter name '" + shown(name) +
              "' must be a letter or '_' followed by letters, digits or '_', at most "
              "256 in all (and not pi or e, the constants)");
  return &declared;
}

Scope::Scope(std::string file, const Json* declared, std::map<std::string, Json> bound,
             std::map<std::string, Json> overrides)
    : file_(std::move(file)),
      declared_(declared),
      bound_(std::move(bound)),
      overrides_(std::move(overrides)) {}

Json Scope::get(const std::string& name) {
  if (auto it = cache_.find(name); it != cache_.end()) return it->second;
  if (auto it = bound_.find(name); it != bound_.end()) return cache_[name] = it->second;
  if (auto it = overrides_.find(name); it != overrides_.end())
    return evaluate(name, it->second, SourceLocation{file_, ""});
  if (declared_ == nullptr || !declared_->contains(name))
    throw DiagramError("unknown parameter '" + shown(name) +
                       "' (parameters here: " + join_or_none(names()) + ")");
  const SourceLocation at{file_, "/parameters/" + name};
  if (in_progress_.count(name))
    throw DiagramError(at, "parameter '" + name + "' is defined in terms of itself");
  const Json& raw = declared_->at(name);
  if (raw.is_null())
    throw DiagramError(
        at, "parameter '" + name + "' has no default and was not given a value by the instance");
  return evaluate(name, raw, at);
}

Json Scope::evaluate(const std::string& name, const Json& raw, const SourceLocation& cycle_at) {
  if (in_progress_.count(name))
    throw DiagramError(cycle_at, "parameter '" + name + "' is defined in terms of itself");
  if (chain_.size() >= kMaxParameterDepth)
    throw DiagramError(
        SourceLocation{file_, "/parameters/" + chain_.front()},
        "parameter '" + chain_.front() + "' is defined through a chain of more than " +
            std::to_string(kMaxParameterDepth) + " parameters ('" + chain_[0] + "' -> '" +
            chain_[1] + "' -> ... -> '" + name + "'); at most " +
            std::to_string(kMaxParameterDepth) + " may be evaluated one inside another");
  in_progress_.insert(name);
  chain_.push_back(name);
  // Left as they were when the evaluation fails: the error ends the load.
  Json value = resolve(raw, "/parameters/" + name);
  chain_.pop_back();
  in_progress_.erase(name);
  return cache_[name] = value;
}

Json Scope::resolve(const Json& value, const std::string& pointer) {
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    if (s.empty() || s[0] != '=') return value;
    try {
      return evaluate_expression(s.substr(1), [&](const std::string& n) { return get(n); });
    } catch (const DiagramError& e) {
      if (e.location()) throw;  // located where a parameter it references is declared
      throw DiagramError(SourceLocation{file_, pointer}, e.what());
    }
  }
  if (value.is_array() || value.is_object()) {
    if (value_depth_ >= kMaxValueDepth)
      throw DiagramError(
          SourceLocation{file_, pointer},
          "nested deeper than " + std::to_string(kMaxValueDepth) + " arrays and objects");
    // Counted down again however resolve_nested leaves (a guard's destructor).
    struct Nesting {
      int& depth;
      ~Nesting() { --depth; }
    } nesting{++value_depth_};
    return resolve_nested(value, pointer);
  }
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    throw DiagramError(SourceLocation{file_, pointer}, "expected a finite number");
  return value;
}

Json Scope::resolve_nested(const Json& value, const std::string& pointer) {
  if (value.is_array()) {
    Json out = Json::array();
    for (std::size_t i = 0; i < value.size(); ++i)
      out.push_back(resolve(value[i], pointer + "/" + std::to_string(i)));
    return out;
  }
  if (value.is_object()) {
    if (value.contains("$include")) return include(value, pointer);
    Json out = Json::object();
    for (const auto& [k, v] : value.items()) out[k] = resolve(v, pointer + "/" + k);
    return out;
  }
  return value;
}

Json Scope::include(const Json& value, const std::string& pointer) {
  const Json& target = value["$include"];
  if (value.size() != 1 || !target.is_string())
    throw DiagramError(SourceLocation{file_, pointer},
                       "expected {\"$include\": \"file.json\"} and nothing else");
  const std::string included =
      find_diagram_file(file_, target.get<std::string>(), {file_, pointer + "/$include"});
  try {
    return read_json_file(included);
  } catch (const DiagramError& e) {
    throw DiagramError(SourceLocation{file_, pointer + "/$include"}, e.what());
  }
}

std::vector<std::string> Scope::names() const {
  std::vector<std::string> out;
  if (declared_ != nullptr)
    for (const auto& [k, v] : declared_->items()) out.push_back(k);
  return out;
}

bool Scope::declares(const std::string& name) const {
  return declared_ != nullptr && declared_->contains(name);
}

}  // namespace flotilla
