#pragma once
// The parameters of one diagram file instance (its "parameters" section): declared defaults,
// values an instance binds or the command line gives, and the evaluation of "=expressions"
// (which may reference other parameters, evaluated on demand, cycles reported) and of
// {"$include": "file.json"} values anywhere in a section.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "framework/engine/params.hpp"

namespace flotilla {

// Bounds on the recursion of a Scope, so that no file can exhaust the stack: a parameter
// evaluated while evaluating kMaxParameterDepth others (p0 = "=p1", p1 = "=p2", ...), and
// a value nested in more than kMaxValueDepth arrays and objects, are refused.
inline constexpr std::size_t kMaxParameterDepth = 1000;
inline constexpr int kMaxValueDepth = 200;

// The names root["parameters"] declares, in file order (none if it is not an object).
std::vector<std::string> declared_parameter_names(const Json& root);

class Scope {
 public:
  // The parameters a diagram file declares: root["parameters"] checked (an object of
  // identifiers other than pi and e), or nullptr if it has none.
  static const Json* declarations(const Json& root, const std::string& file);

  // `bound`: values an instance gives (already evaluated in the including file);
  // `overrides`: values from the command line, expressions over this file's parameters.
  Scope(std::string file, const Json* declared, std::map<std::string, Json> bound,
        std::map<std::string, Json> overrides = {});

  // The value of a parameter; DiagramError for an unknown one (unlocated: the caller
  // knows where it was referenced), a cycle or a missing default.
  Json get(const std::string& name);

  // `value` with every "=expression" string inside it evaluated and every {"$include"}
  // replaced by the document it names; `pointer` locates value in the file.
  Json resolve(const Json& value, const std::string& pointer);

  std::vector<std::string> names() const;
  bool declares(const std::string& name) const;

 private:
  // {"$include": "path"}: the JSON document at path (relative to this file), e.g. a
  // vessel model file; it is taken as data (no expressions are evaluated inside).
  // resolve() of an array or an object: each element resolved.
  Json resolve_nested(const Json& value, const std::string& pointer);
  Json include(const Json& value, const std::string& pointer);
  // Evaluates `raw` as the value of `name`, guarding against cycles.
  Json evaluate(const std::string& name, const Json& raw, const SourceLocation& cycle_at);

  std::string file_;
  const Json* declared_;
  std::map<std::string, Json> bound_;
  std::map<std::string, Json> overrides_;
  std::map<std::string, Json> cache_;
  std::set<std::string> in_progress_;
  std::vector<std::string> chain_;  // the parameters being evaluated, outermost first
  int value_depth_ = 0;             // arrays and objects that resolve() is inside
};

}  // namespace flotilla
