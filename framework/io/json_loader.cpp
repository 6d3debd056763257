#include "framework/io/json_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/log_columns.hpp"
#include "framework/engine/registry.hpp"
#include "framework/io/expression.hpp"
#include "framework/io/figure_spec.hpp"

namespace flotilla {

namespace fs = std::filesystem;

namespace {

std::string type_name(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

// A letter or '_' followed by letters, digits or '_' (at most 256 characters).
bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 256) return false;
  auto alpha = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (!alpha(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return alpha(c) || std::isdigit(static_cast<unsigned char>(c));
  });
}

// nlohmann's parser and the loader recurse per nesting level; deeper documents are refused
// before parsing so that no input can exhaust the stack.
constexpr int kMaxNesting = 200;

int nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{')
      deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}')
      --depth;
  }
  return deepest;
}

// Reads and parses a file; errors give line and column.
Json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiagramError(path + ": cannot open the file (does it exist?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError(path + ": arrays and objects nested deeper than " +
                       std::to_string(kMaxNesting) + " levels");
  try {
    return Json::parse(text);
  } catch (const Json::out_of_range& e) {
    // nlohmann names the number ("number overflow parsing '1e999'"); find it for a line.
    std::string where;
    const std::string what = e.what();
    const auto open = what.find('\'');
    const auto close = what.rfind('\'');
    if (open != std::string::npos && close > open + 1) {
      const std::string number = what.substr(open + 1, close - open - 1);
      if (const auto at = text.find(number); at != std::string::npos) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
        const auto line_start = text.rfind('\n', at);
        const auto column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
        where = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
      }
    }
    throw DiagramError(path + ": " + where + "a number does not fit a double (" + what + ")");
  } catch (const Json::parse_error& e) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
    throw DiagramError(path + ": not valid JSON: line " + std::to_string(line) + ", column " +
                       std::to_string(column) + ": " + what);
  }
}

// The parameters of one diagram file instance: declared defaults, instance bindings,
// evaluated on demand (expressions may reference other parameters), cycles reported.
class Scope {
 public:
  // `bound`: values an instance gives (already evaluated in the including file);
  // `overrides`: values from the command line, expressions over this file's parameters.
  Scope(std::string file, const Json* declared, std::map<std::string, Json> bound,
        std::map<std::string, Json> overrides = {})
      : file_(std::move(file)),
        declared_(declared),
        bound_(std::move(bound)),
        overrides_(std::move(overrides)) {}

  Json get(const std::string& name) {
    if (auto it = cache_.find(name); it != cache_.end()) return it->second;
    if (auto it = bound_.find(name); it != bound_.end()) return cache_[name] = it->second;
    if (auto it = overrides_.find(name); it != overrides_.end()) {
      if (!in_progress_.insert(name).second)
        throw DiagramError(file_ + ": parameter '" + name + "' is defined in terms of itself");
      Json value = resolve(it->second, "/parameters/" + name);
      in_progress_.erase(name);
      return cache_[name] = value;
    }
    if (declared_ == nullptr || !declared_->contains(name))
      throw DiagramError("unknown parameter '" + name +
                         "' (parameters here: " + join_or_none(names()) + ")");
    if (!in_progress_.insert(name).second)
      throw DiagramError(file_ + ": /parameters/" + name + ": parameter '" + name +
                         "' is defined in terms of itself");
    const Json& raw = declared_->at(name);
    if (raw.is_null())
      throw DiagramError(file_ + ": /parameters/" + name + ": parameter '" + name +
                         "' has no default and was not given a value by the instance");
    Json value = resolve(raw, "/parameters/" + name);
    in_progress_.erase(name);
    return cache_[name] = value;
  }

  // Evaluates every "=expression" string inside value.
  Json resolve(const Json& value, const std::string& path) {
    if (value.is_string()) {
      const auto& s = value.get_ref<const std::string&>();
      if (s.empty() || s[0] != '=') return value;
      try {
        return evaluate_expression(s.substr(1), [&](const std::string& n) { return get(n); });
      } catch (const DiagramError& e) {
        const std::string what = e.what();
        if (what.rfind(file_, 0) == 0) throw;
        throw DiagramError(file_ + ": " + path + ": " + what);
      }
    }
    if (value.is_array()) {
      Json out = Json::array();
      for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(resolve(value[i], path + "/" + std::to_string(i)));
      return out;
    }
    if (value.is_object()) {
      if (value.contains("$include")) return include(value, path);
      Json out = Json::object();
      for (const auto& [k, v] : value.items()) out[k] = resolve(v, path + "/" + k);
      return out;
    }
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
      throw DiagramError(file_ + ": " + path + ": expected a finite number");
    return value;
  }

  // {"$include": "path"}: the JSON document at path (relative to this file), e.g. a
  // vessel model file; it is taken as data (no expressions are evaluated inside).
  Json include(const Json& value, const std::string& path) {
    const Json& target = value["$include"];
    if (value.size() != 1 || !target.is_string())
      throw DiagramError(file_ + ": " + path +
                         ": expected {\"$include\": \"file.json\"} and nothing else");
    const fs::path included = fs::path(file_).parent_path() / target.get<std::string>();
    try {
      return read_json(included.lexically_normal().string());
    } catch (const DiagramError& e) {
      throw DiagramError(file_ + ": " + path + "/$include: " + e.what());
    }
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    if (declared_ != nullptr)
      for (const auto& [k, v] : declared_->items()) out.push_back(k);
    return out;
  }
  bool declares(const std::string& name) const {
    return declared_ != nullptr && declared_->contains(name);
  }

 private:
  std::string file_;
  const Json* declared_;
  std::map<std::string, Json> bound_;
  std::map<std::string, Json> overrides_;
  std::map<std::string, Json> cache_;
  std::set<std::string> in_progress_;
};

class Loader {
 public:
  explicit Loader(const LoadOptions& options) : options_(options) {}

  LoadedDiagram load(const std::string& path) {
    LoadedDiagram out;
    out.file = path;
    Json root = read_json(path);
    check_object(root, path, "", "a diagram object with \"blocks\"",
                 {"$schema", "name", "description", "parameters", "blocks", "connections",
                  "variants", "log", "solver", "metrics", "figures", "comment"});
    for (const auto& [name, value] : options_.parameters)
      if (!root.contains("parameters") || !root["parameters"].is_object() ||
          !root["parameters"].contains(name))
        throw DiagramError(path + ": --param " + name + ": the diagram has no parameter '" + name +
                           "' (its parameters: " + join_or_none(parameter_names(root)) + ")");
    std::map<std::string, Json> bound(options_.parameters.begin(), options_.parameters.end());
    Scope scope = load_file(path, root, "", std::move(bound), {}, &out);
    for (const auto& [name, choice] : options_.variants)
      if (!used_variant_overrides_.count(name)) {
        std::vector<std::string> known;
        for (const auto& v : variants_)
          known.push_back(v.path + " (" + join_or_none(v.choices, "|") + ")");
        throw DiagramError(path + ": --variant " + name + "=" + choice +
                           ": the diagram has no variant '" + name +
                           "' (its variants: " + join_or_none(known) + ")");
      }
    if (root.contains("name")) out.name = string_at(root, "name", path, "");
    if (root.contains("description")) out.description = string_at(root, "description", path, "");
    for (const auto& n : scope.names()) out.parameters[n] = scope.get(n);
    out.solver = parse_solver(root, path, scope);
    if (root.contains("metrics")) {
      out.metrics = parse_metrics(scope.resolve(root["metrics"], "/metrics"), path + ": /metrics");
    }
    if (root.contains("figures")) {
      out.figures = scope.resolve(root["figures"], "/figures");
      validate_figures(out.figures, path + ": /figures");
    }
    out.system = std::move(builder_).build();
    out.variants = variants_;
    // Log references are checked now, so that a bad one is a load error.
    for (const auto& [column, reference] : out.log) {
      try {
        out.system.signal(reference);
      } catch (const DiagramError& e) {
        throw DiagramError(path + ": /log/" + column + ": " + e.what());
      }
    }
    // Metrics and figures read logged columns: each must be one; figures name variants
    // of the diagram and their choices.
    std::set<std::string> logged{"time"};
    for (const auto& c : resolve_log(out.system, out.log)) logged.insert(c.name);
    for (const auto& [variant, figures] : out.figures.items()) {
      std::set<std::string> choices;
      for (const auto& v : out.variants)
        if (v.name == variant || v.path == variant)
          choices.insert(v.choices.begin(), v.choices.end());
      if (choices.empty())
        throw DiagramError(path + ": /figures/" + variant + ": the diagram has no variant '" +
                           variant + "'");
      for (std::size_t f = 0; f < figures.size(); ++f)
        for (std::size_t p = 0; p < figures[f]["panels"].size(); ++p) {
          const Json& panel = figures[f]["panels"][p];
          for (std::size_t k = 0; k < panel["series"].size(); ++k) {
            const Json& series = panel["series"][k];
            const std::string at = path + ": /figures/" + variant + "/" + std::to_string(f) +
                                   "/panels/" + std::to_string(p) + "/series/" + std::to_string(k);
            const std::string choice = series.contains("choice")
                                           ? series["choice"].get<std::string>()
                                           : panel["choice"].get<std::string>();
            if (!choices.count(choice))
              throw DiagramError(at + ": variant '" + variant + "' has no choice '" + choice + "'");
            for (const char* axis : {"x", "y"})
              if (!logged.count(series[axis].get<std::string>()))
                throw DiagramError(at + "/" + axis + ": column '" +
                                   series[axis].get<std::string>() +
                                   "' is not logged (add it to \"log\")");
          }
        }
    }
    if (!out.metrics.empty()) {
      for (const auto& m : out.metrics)
        for (const auto& column : metric_columns({m}))
          if (!logged.count(column))
            throw DiagramError(path + ": /metrics/" + m.name + ": column '" + column +
                               "' is not logged (add it to \"log\")");
    }
    return out;
  }

 private:
  static std::vector<std::string> parameter_names(const Json& root) {
    std::vector<std::string> out;
    if (root.contains("parameters") && root["parameters"].is_object())
      for (const auto& [k, v] : root["parameters"].items()) out.push_back(k);
    return out;
  }

  static void check_object(const Json& v, const std::string& file, const std::string& path,
                           const std::string& expected, const std::set<std::string>& allowed) {
    if (!v.is_object())
      throw DiagramError(file + ": " + (path.empty() ? "/" : path) + ": expected " + expected +
                         ", got " + type_name(v));
    for (const auto& [k, value] : v.items())
      if (!allowed.count(k))
        throw DiagramError(
            file + ": " + path + "/" + k + ": unknown key '" + k + "' (allowed here: " +
            join_or_none(std::vector<std::string>(allowed.begin(), allowed.end())) + ")");
  }

  static std::string string_at(const Json& obj, const std::string& key, const std::string& file,
                               const std::string& path) {
    const Json& v = obj.at(key);
    if (!v.is_string())
      throw DiagramError(file + ": " + path + "/" + key + ": expected a string, got " +
                         type_name(v));
    return v.get<std::string>();
  }

  static const Json& array_at(const Json& obj, const std::string& key, const std::string& file,
                              const std::string& path) {
    const Json& v = obj.at(key);
    if (!v.is_array())
      throw DiagramError(file + ": " + path + "/" + key + ": expected an array, got " +
                         type_name(v));
    return v;
  }

  enum class Kind { kLeaf, kInport, kOutport, kSubsystem };
  struct LocalBlock {
    Kind kind = Kind::kLeaf;
    std::string path;                  // JSON path of its declaration
    std::vector<std::string> inports;  // for subsystems: their ports
    std::vector<std::string> outports;
    std::string file;  // for subsystems
  };

  struct Fragment {
    const Json* json;
    std::string path;  // JSON path of the fragment ("" for the file itself)
  };

  Scope load_file(const std::string& file, const Json& root, const std::string& prefix,
                  std::map<std::string, Json> bound,
                  const std::map<std::string, std::string>& bound_variants, LoadedDiagram* top,
                  std::vector<std::string>* inports = nullptr,
                  std::vector<std::string>* outports = nullptr) {
    const fs::path canonical = fs::weakly_canonical(fs::path(file));
    for (const auto& f : stack_)
      if (f == canonical.string())
        throw DiagramError(file + ": the subsystem includes itself (through " +
                           join_or_none(stack_, " -> ") + ")");
    stack_.push_back(canonical.string());

    const Json* declared = nullptr;
    if (root.contains("parameters")) {
      if (!root["parameters"].is_object())
        throw DiagramError(file + ": /parameters: expected an object {name: value}, got " +
                           type_name(root["parameters"]));
      declared = &root["parameters"];
      for (const auto& [pname, value] : declared->items())
        if (!is_identifier(pname) || pname == "pi" || pname == "e")
          throw DiagramError(file + ": /parameters/" + pname + ": parameter name '" + pname +
                             "' must be a letter or '_' followed by letters, digits or '_' (and "
                             "not pi or e, the constants)");
    }
    // The top-level file's values come from the command line; a subsystem's from its instance.
    Scope scope = top != nullptr ? Scope(file, declared, {}, std::move(bound))
                                 : Scope(file, declared, std::move(bound));

    if (!root.contains("blocks"))
      throw DiagramError(file + ": /: missing \"blocks\" (an array of blocks)");
    std::vector<Fragment> fragments{{&root, ""}};
    if (root.contains("variants")) {
      const Json& variants = root["variants"];
      if (!variants.is_object())
        throw DiagramError(file + ": /variants: expected an object of variants, got " +
                           type_name(variants));
      for (const auto& [vname, spec] : variants.items()) {
        const std::string vpath = "/variants/" + vname;
        if (!is_identifier(vname))
          throw DiagramError(file + ": " + vpath + ": variant name '" + vname +
                             "' must be a letter or '_' followed by letters, digits or '_'");
        check_object(spec, file, vpath, "a variant {\"default\", \"choices\"}",
                     {"default", "choices", "description"});
        if (!spec.contains("choices") || !spec["choices"].is_object() || spec["choices"].empty())
          throw DiagramError(file + ": " + vpath + "/choices: expected an object of named choices");
        std::vector<std::string> choices;
        for (const auto& [c, fragment] : spec["choices"].items()) {
          choices.push_back(c);
          const std::string cp = vpath + "/choices/" + c;
          check_object(fragment, file, cp, "a choice {\"blocks\", \"connections\"}",
                       {"blocks", "connections", "description"});
          for (const char* key : {"blocks", "connections"})
            if (fragment.contains(key)) array_at(fragment, key, file, cp);
        }
        if (spec.contains("default") &&
            !spec["choices"].contains(string_at(spec, "default", file, vpath)))
          throw DiagramError(file + ": " + vpath + "/default: no choice '" +
                             spec["default"].get<std::string>() +
                             "' (choices: " + join_or_none(choices) + ")");
        std::string choice;
        std::string source;
        if (spec.contains("default")) {
          choice = string_at(spec, "default", file, vpath);
          source = file + ": " + vpath + "/default";
        }
        if (auto it = bound_variants.find(vname); it != bound_variants.end()) {
          choice = it->second;
          source = "the binding at " + instance_origins_.back() + "/variants/" + vname;
        }
        const std::string full = prefix + vname;
        for (const std::string& key : {vname, full})
          if (auto it = options_.variants.find(key); it != options_.variants.end()) {
            choice = it->second;
            source = "--variant " + key + "=" + choice;
            used_variant_overrides_.insert(key);
          }
        if (choice.empty())
          throw DiagramError(
              file + ": " + vpath +
              ": no \"default\" and no choice given (choices: " + join_or_none(choices) + ")");
        if (!spec["choices"].contains(choice))
          throw DiagramError(file + ": " + vpath + ": " + source + ": no choice '" + choice +
                             "' (choices: " + join_or_none(choices) + ")");
        variants_.push_back({full, vname, choice, choices, file + ": " + vpath});
        const std::string cpath = vpath + "/choices/" + choice;
        check_object(spec["choices"][choice], file, cpath, "a choice {\"blocks\", \"connections\"}",
                     {"blocks", "connections", "description"});
        fragments.push_back({&spec["choices"][choice], cpath});
      }
    }

    // Declare every block of the file and of its active variant choices.
    std::map<std::string, LocalBlock> locals;
    for (const auto& fragment : fragments) {
      if (!fragment.json->contains("blocks")) continue;
      const Json& blocks = array_at(*fragment.json, "blocks", file, fragment.path);
      for (std::size_t i = 0; i < blocks.size(); ++i)
        declare_block(file, blocks[i], fragment.path + "/blocks/" + std::to_string(i), prefix,
                      scope, locals);
    }
    for (const auto& fragment : fragments) {
      if (!fragment.json->contains("connections")) continue;
      const Json& conns = array_at(*fragment.json, "connections", file, fragment.path);
      for (std::size_t i = 0; i < conns.size(); ++i)
        connect(file, conns[i], fragment.path + "/connections/" + std::to_string(i), prefix,
                locals);
    }
    if (top != nullptr && root.contains("log")) {
      const Json& log = root["log"];
      if (!log.is_object())
        throw DiagramError(file + ": /log: expected an object {column: \"block.port\"}, got " +
                           type_name(log));
      for (const auto& [column, ref] : log.items()) {
        if (!ref.is_string())
          throw DiagramError(file + ": /log/" + column +
                             ": expected a signal reference \"block.port\", got " + type_name(ref));
        if (column.empty() || column.find_first_of(",\"\n\r") != std::string::npos)
          throw DiagramError(
              file + ": /log/" + column +
              ": a column name must be non-empty, without commas, quotes or line breaks");
        top->log.emplace_back(
            column, log_reference(file, ref.get<std::string>(), "/log/" + column, locals));
      }
    }
    for (const auto& [name, local] : locals) {
      if (inports != nullptr && local.kind == Kind::kInport) inports->push_back(name);
      if (outports != nullptr && local.kind == Kind::kOutport) outports->push_back(name);
    }
    stack_.pop_back();
    return scope;
  }

  void declare_block(const std::string& file, const Json& spec, const std::string& path,
                     const std::string& prefix, Scope& scope,
                     std::map<std::string, LocalBlock>& locals) {
    check_object(spec, file, path, "a block {\"name\", \"type\", \"params\"}",
                 {"name", "type", "params", "subsystem", "variants", "description", "comment"});
    if (!spec.contains("name")) throw DiagramError(file + ": " + path + ": missing \"name\"");
    const std::string name = string_at(spec, "name", file, path);
    if (!is_identifier(name))
      throw DiagramError(file + ": " + path + "/name: block name '" + name +
                         "' must be a letter or '_' followed by letters, digits or '_'");
    if (auto it = locals.find(name); it != locals.end())
      throw DiagramError(file + ": " + path + "/name: duplicate block name '" + name +
                         "' (also at " + it->second.path + ")");
    const std::string full = prefix + name;
    const std::string origin = file + ": " + path;
    const bool is_subsystem = spec.contains("subsystem");
    if (is_subsystem == spec.contains("type"))
      throw DiagramError(origin +
                         ": a block has either \"type\" (a block type) or \"subsystem\" (a "
                         "diagram file), not " +
                         (is_subsystem ? "both" : "neither"));
    Json params = Json::object();
    if (spec.contains("params")) {
      if (!spec["params"].is_object())
        throw DiagramError(origin + "/params: expected an object of parameters, got " +
                           type_name(spec["params"]));
      params = scope.resolve(spec["params"], path + "/params");
    }
    LocalBlock local;
    local.path = path;

    if (is_subsystem) {
      const std::string rel = string_at(spec, "subsystem", file, path);
      const fs::path sub = fs::path(file).parent_path() / rel;
      local.kind = Kind::kSubsystem;
      local.file = sub.lexically_normal().string();
      std::map<std::string, std::string> bound_variants;
      if (spec.contains("variants")) {
        const Json& v = spec["variants"];
        if (!v.is_object())
          throw DiagramError(origin + "/variants: expected {variant: choice}, got " + type_name(v));
        for (const auto& [k, c] : v.items()) {
          if (!c.is_string())
            throw DiagramError(origin + "/variants/" + k + ": expected a choice name, got " +
                               type_name(c));
          bound_variants[k] = c.get<std::string>();
        }
      }
      Json sub_root;
      try {
        sub_root = read_json(local.file);
      } catch (const DiagramError& e) {
        throw DiagramError(origin + "/subsystem: " + e.what());
      }
      check_object(sub_root, local.file, "", "a diagram object with \"blocks\"",
                   {"$schema", "name", "description", "parameters", "blocks", "connections",
                    "variants", "log", "solver", "metrics", "figures", "comment"});
      std::map<std::string, Json> bound;
      for (const auto& [k, value] : params.items()) {
        const auto declared = parameter_names(sub_root);
        if (std::find(declared.begin(), declared.end(), k) == declared.end())
          throw DiagramError(origin + "/params/" + k + ": subsystem '" + local.file +
                             "' has no parameter '" + k +
                             "' (its parameters: " + join_or_none(declared) + ")");
        bound[k] = value;
      }
      for (const auto& [k, c] : bound_variants) {
        bool found = sub_root.contains("variants") && sub_root["variants"].is_object() &&
                     sub_root["variants"].contains(k);
        if (!found)
          throw DiagramError(origin + "/variants/" + k + ": subsystem '" + local.file +
                             "' has no variant '" + k + "'");
      }
      // Its exported ports (Inport/Outport blocks, those of active variant choices included).
      // An error inside it also says which instance, declared where, brought it in.
      try {
        instance_origins_.push_back(origin);
        load_file(local.file, sub_root, full + "/", std::move(bound), bound_variants, nullptr,
                  &local.inports, &local.outports);
        instance_origins_.pop_back();
      } catch (const DiagramError& e) {
        throw DiagramError(std::string(e.what()) + "\n  in subsystem instance '" + full + "' (" +
                           origin + ")");
      }
      locals.emplace(name, std::move(local));
      return;
    }

    const std::string type = string_at(spec, "type", file, path);
    if (spec.contains("variants"))
      throw DiagramError(origin + "/variants: only a subsystem instance binds variants");
    if (type == "Inport" || type == "Outport") {
      Params p(params, origin + "/params");
      for (const auto& [k, v] : params.items())
        if (k != "width")
          throw DiagramError(origin + "/params/" + k + ": unknown parameter '" + k + "' for " +
                             type + " (it takes: width)");
      const auto width = p.integer("width", 1);
      if (width < 1 || width > kMaxWidth)
        throw DiagramError(origin + "/params/width: expected an integer from 1 to " +
                           std::to_string(kMaxWidth));
      const bool in = type == "Inport";
      const std::string owner = prefix.empty()
                                    ? "the top-level diagram"
                                    : "subsystem '" + prefix.substr(0, prefix.size() - 1) + "'";
      std::string description =
          std::string(in ? "input" : "output") + " port '" + name + "' of " + owner;
      if (prefix.empty() && in)
        description +=
            " (an Inport exports an input of a subsystem file; in the diagram that is "
            "run, nothing drives it)";
      builder_.add_port(full, static_cast<int>(width), description, SourceLocation{file, path});
      local.kind = in ? Kind::kInport : Kind::kOutport;
      locals.emplace(name, std::move(local));
      return;
    }
    if (Registry::global().find(type) == nullptr)
      throw DiagramError(origin + "/type: " + Registry::global().unknown_type_message(type));
    check_widths(params, origin + "/params");
    builder_.add(full, Registry::global().make(type, Params(params, origin + "/params")),
                 SourceLocation{file, path}, type);
    locals.emplace(name, std::move(local));
  }

  // Guards against sizes that would exhaust memory: any integer "width"-like value.
  static constexpr std::int64_t kMaxWidth = 10'000'000;
  static void check_widths(const Json& params, const std::string& where) {
    for (const auto& [k, v] : params.items())
      if ((k == "width" || k == "size" || k == "inputs") && v.is_number() &&
          (v.get<double>() > static_cast<double>(kMaxWidth)))
        throw DiagramError(where + "/" + k + ": " + v.dump() + " is too large (at most " +
                           std::to_string(kMaxWidth) + ")");
  }

  // Splits "a.p" into ("a", "p"); "a" alone into ("a", "").
  static std::pair<std::string, std::string> split(const std::string& ref) {
    const auto dot = ref.find('.');
    if (dot == std::string::npos) return {ref, ""};
    return {ref.substr(0, dot), ref.substr(dot + 1)};
  }

  std::string endpoint(const std::string& file, const std::string& ref, bool source,
                       const std::string& path, const std::string& prefix,
                       const std::map<std::string, LocalBlock>& locals) {
    const auto [block, port] = split(ref);
    auto it = locals.find(block);
    if (it == locals.end()) {
      std::vector<std::string> known;
      for (const auto& [k, v] : locals) known.push_back(k);
      throw DiagramError(file + ": " + path + ": unknown block '" + block + "' in '" + ref +
                         "' (blocks here: " + join_or_none(known) + ")");
    }
    const LocalBlock& local = it->second;
    switch (local.kind) {
      case Kind::kLeaf:
        return prefix + ref;
      case Kind::kInport:
        if (!source)
          throw DiagramError(
              file + ": " + path + ": '" + ref +
              "' is an Inport: inside its diagram it is a source, not a destination");
        if (!port.empty() && port != "y")
          throw DiagramError(file + ": " + path + ": Inport '" + block +
                             "' has one output; write '" + block + "'");
        return prefix + block + ".y";
      case Kind::kOutport:
        if (source)
          throw DiagramError(
              file + ": " + path + ": '" + ref +
              "' is an Outport: inside its diagram it is a destination, not a source");
        if (!port.empty() && port != "u")
          throw DiagramError(file + ": " + path + ": Outport '" + block +
                             "' has one input; write '" + block + "'");
        return prefix + block + ".u";
      case Kind::kSubsystem: {
        const auto& ports = source ? local.outports : local.inports;
        const auto& other = source ? local.inports : local.outports;
        std::string p = port;
        if (p.empty() && ports.size() == 1) p = ports[0];
        if (std::find(ports.begin(), ports.end(), p) == ports.end()) {
          const bool wrong_direction = std::find(other.begin(), other.end(), p) != other.end();
          throw DiagramError(file + ": " + path + ": " +
                             (wrong_direction
                                  ? "'" + ref + "' is an " + (source ? "input" : "output") +
                                        " of subsystem '" + block + "'; "
                                  : "subsystem '" + block + "' (" + local.file + ") has no " +
                                        (source ? "output" : "input") + " port '" + p + "'; ") +
                             "its " + (source ? "outputs" : "inputs") + ": " + join_or_none(ports));
        }
        return prefix + block + "/" + p + (source ? ".y" : ".u");
      }
    }
    return {};
  }

  void connect(const std::string& file, const Json& spec, const std::string& path,
               const std::string& prefix, const std::map<std::string, LocalBlock>& locals) {
    check_object(spec, file, path,
                 "a connection {\"from\": \"block.port\", \"to\": \"block.port\"}",
                 {"from", "to", "comment"});
    if (!spec.contains("from") || !spec.contains("to"))
      throw DiagramError(file + ": " + path + ": a connection needs \"from\" and \"to\"");
    const std::string from = string_at(spec, "from", file, path);
    const std::string src = endpoint(file, from, true, path + "/from", prefix, locals);
    std::vector<std::pair<std::string, std::string>> targets;
    const Json& to = spec["to"];
    if (to.is_string()) {
      targets.emplace_back(to.get<std::string>(), path + "/to");
    } else if (to.is_array() && !to.empty()) {
      for (std::size_t i = 0; i < to.size(); ++i) {
        if (!to[i].is_string())
          throw DiagramError(file + ": " + path + "/to/" + std::to_string(i) +
                             ": expected \"block.port\", got " + type_name(to[i]));
        targets.emplace_back(to[i].get<std::string>(), path + "/to/" + std::to_string(i));
      }
    } else {
      throw DiagramError(file + ": " + path +
                         "/to: expected \"block.port\" or a non-empty array of them, got " +
                         type_name(to));
    }
    for (const auto& [target, tpath] : targets)
      builder_.connect(src, endpoint(file, target, false, tpath, prefix, locals),
                       SourceLocation{file, path});
  }

  std::string log_reference(const std::string& file, const std::string& ref,
                            const std::string& path,
                            const std::map<std::string, LocalBlock>& locals) {
    std::string base = ref, index;
    if (auto open = ref.find('['); open != std::string::npos) {
      base = ref.substr(0, open);
      index = ref.substr(open);
    }
    if (base.find('/') != std::string::npos) return ref;  // a flattened path inside a subsystem
    const auto [block, port] = split(base);
    auto it = locals.find(block);
    if (it == locals.end()) return ref;  // reported by the System with its known names
    if (it->second.kind == Kind::kSubsystem) {
      std::string p = port;
      if (p.empty() && it->second.outports.size() == 1) p = it->second.outports[0];
      if (std::find(it->second.outports.begin(), it->second.outports.end(), p) ==
          it->second.outports.end())
        throw DiagramError(file + ": " + path + ": subsystem '" + block + "' has no output port '" +
                           p + "' (its outputs: " + join_or_none(it->second.outports) + ")");
      return block + "/" + p + ".y" + index;
    }
    if (it->second.kind == Kind::kInport || it->second.kind == Kind::kOutport) {
      if (!port.empty() && port != "y")
        throw DiagramError(file + ": " + path + ": '" + block + "' is an " +
                           (it->second.kind == Kind::kInport ? "Inport" : "Outport") +
                           " with one signal; write '" + block + "'");
      return block + ".y" + index;
    }
    return ref;
  }

  SolverSettings parse_solver(const Json& root, const std::string& file, Scope& scope) {
    SolverSettings s;
    if (!root.contains("solver")) return s;
    check_object(root["solver"], file, "/solver", "an object of solver settings",
                 {"method", "linear_solver", "rtol", "atol", "max_step", "initial_step",
                  "max_steps", "rk4_step", "t_start", "t_final", "output_interval", "comment"});
    Json raw = root["solver"];
    raw.erase("comment");
    const Json solver = scope.resolve(raw, "/solver");
    Params p(solver, file + ": /solver");
    try {
      if (p.has("method")) s.method = parse_method(p.string("method"));
    } catch (const DiagramError& e) {
      throw DiagramError(file + ": /solver/method: " + e.what());
    }
    try {
      if (p.has("linear_solver")) s.linear_solver = parse_linear_solver(p.string("linear_solver"));
    } catch (const DiagramError& e) {
      throw DiagramError(file + ": /solver/linear_solver: " + e.what());
    }
    s.relative_tolerance = p.scalar("rtol", s.relative_tolerance);
    s.absolute_tolerance = p.scalar("atol", s.absolute_tolerance);
    s.max_step = p.scalar("max_step", s.max_step);
    s.initial_step = p.scalar("initial_step", s.initial_step);
    s.max_steps = static_cast<long>(p.integer("max_steps", s.max_steps));
    s.rk4_step = p.scalar("rk4_step", s.rk4_step);
    s.start_time = p.scalar("t_start", s.start_time);
    s.final_time = p.scalar("t_final", s.final_time);
    s.output_interval = p.scalar("output_interval", s.output_interval);
    try {
      validate(s);
    } catch (const SolverSettingError& e) {
      throw DiagramError(file + ": /solver/" + e.key() + ": " + e.what());
    }
    return s;
  }

  const LoadOptions& options_;
  DiagramBuilder builder_;
  std::vector<std::string> stack_;
  std::vector<std::string> instance_origins_;  // where each open subsystem instance is declared
  std::vector<VariantInfo> variants_;
  std::set<std::string> used_variant_overrides_;
};

}  // namespace

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options) {
  Loader loader(options);
  try {
    return loader.load(path);
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    // Errors from the builder name blocks and ports; make sure the file is named too.
    if (what.find(".json") == std::string::npos && what.rfind(path, 0) != 0)
      throw DiagramError(path + ": " + what);
    throw;
  }
}

Json read_json_file(const std::string& path) {
  return read_json(path);
}

Json parse_command_line_value(const std::string& text) {
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError("'" + text.substr(0, 40) + "...': nested deeper than " +
                       std::to_string(kMaxNesting) + " levels");
  try {
    return Json::parse(text);
  } catch (const Json::out_of_range& e) {
    throw DiagramError("'" + text + "': a number does not fit a double");
  } catch (const Json::parse_error&) {
    return Json("=" + text);
  }
}

}  // namespace flotilla
