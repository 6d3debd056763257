#include "framework/io/json_loader.hpp"

#include <algorithm>
#include <filesystem>

#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/log_columns.hpp"
#include "framework/engine/parameters_in_scope.hpp"
#include "framework/engine/plugins.hpp"
#include "framework/engine/registry.hpp"
#include "framework/io/diagram_file.hpp"
#include "framework/io/figure_spec.hpp"
#include "framework/io/file_cache.hpp"
#include "framework/io/json_shape.hpp"
#include "framework/io/parameter_scope.hpp"
#include "framework/io/subsystems.hpp"
#include "framework/io/variants.hpp"

namespace flotilla {

namespace {

using Kind = LocalBlock::Kind;

// One file of the diagram as it is loaded: where it is, its instance path, its parameters.
struct FileContext {
  const std::string& file;
  const std::string& prefix;  // "vessel1/" inside instance vessel1, "" at top level
  Scope& scope;
  LocalBlocks& locals;
};

// The ports a subsystem file exports (its Inport and Outport blocks).
struct Exports {
  std::vector<std::string> inports;
  std::vector<std::string> outports;
};

class Loader {
 public:
  explicit Loader(const LoadOptions& o)
      : options_(o), variants_(o.variants, o.style), files_(o.files ? *o.files : own_files_) {}

  // Loads the file at `path`, or `given` (its text already parsed) as if it were that file.
  LoadedDiagram load(const std::string& path, const Json* given = nullptr) {
    LoadedDiagram out;
    out.file = path;
    if (given != nullptr) check_diagram_keys(*given, path);
    const Json& root = given != nullptr ? *given : files_.document(path);
    const std::vector<std::string> declared = declared_parameter_names(root);
    for (const auto& [name, value] : options_.parameters)
      if (std::find(declared.begin(), declared.end(), name) == declared.end())
        throw DiagramError(SourceLocation{path, ""},
                           parameter_override_text(options_.style, shown(name)) +
                               ": the diagram has no parameter '" + shown(name) +
                               "' (its parameters: " + join_or_none(declared) + ")");
    std::map<std::string, Json> values(options_.parameters.begin(), options_.parameters.end());
    Scope scope = load_file(path, root, "", {}, std::move(values), {}, nullptr, &out);
    variants_.check_overrides_used(path);
    if (root.contains("name")) out.name = string_at(root, "name", SourceLocation{path, ""});
    if (root.contains("description"))
      out.description = string_at(root, "description", SourceLocation{path, ""});
    for (const auto& n : scope.names()) out.parameters[n] = scope.get(n);
    out.solver = solver(root, path, scope);
    if (root.contains("metrics"))
      out.metrics = parse_metrics(scope.resolve(root["metrics"], "/metrics"), {path, "/metrics"});
    if (root.contains("figures")) {
      out.figures = scope.resolve(root["figures"], "/figures");
      validate_figures(out.figures, {path, "/figures"});
    }
    out.system = std::move(builder_).build();
    out.variants = variants_.chosen();
    out.plugins = plugins_;
    out.conditions = std::move(conditions_);
    check_log_references(out);
    return out;
  }

 private:
  // Loads one file: its blocks and connections (those of its active variant choices too)
  // and, for the top-level file (`top`), its log. `bound`: the parameter values its
  // instance gives; `overrides`: the command line's (top level); `variants`: the choices
  // its instance binds. An error without a location is located in this file.
  Scope load_file(const std::string& file, const Json& root, const std::string& prefix,
                  std::map<std::string, Json> bound, std::map<std::string, Json> overrides,
                  const std::map<std::string, std::string>& variants,
                  const SourceLocation* instance, LoadedDiagram* top, Exports* exports = nullptr) {
    try {
      const std::string& canonical = files_.canonical_path(file);
      for (const auto& f : stack_)
        if (f == canonical)
          throw DiagramError(SourceLocation{file, ""}, "the subsystem includes itself (through " +
                                                           join_or_none(stack_, " -> ") + ")");
      if (stack_.size() >= kMaxSubsystemDepth)
        throw DiagramError(SourceLocation{file, ""},
                           "subsystems nested more than " + std::to_string(kMaxSubsystemDepth) +
                               " files deep (the outermost: " + stack_.front() + ")");
      stack_.push_back(canonical);
      load_plugins(root, file);
      Scope scope(file, Scope::declarations(root, file), std::move(bound), std::move(overrides));
      if (!root.contains("blocks"))
        throw DiagramError(SourceLocation{file, "/"}, "missing \"blocks\" (an array of blocks)");
      const auto fragments = variants_.fragments(root, file, prefix, variants,
                                                 instance ? *instance : SourceLocation{});
      LocalBlocks locals;
      FileContext here{file, prefix, scope, locals};
      for_each_entry(fragments, "blocks", file, [&](const Json& spec, const std::string& pointer) {
        declare_block(here, spec, pointer);
      });
      for_each_entry(
          fragments, "connections", file,
          [&](const Json& spec, const std::string& pointer) { connect(here, spec, pointer); });
      if (top != nullptr && root.contains("log")) read_log(root["log"], file, locals, *top);
      if (root.contains("conditions"))
        evaluate_conditions(root["conditions"], file, prefix, scope, conditions_);
      for (const auto& [name, local] : locals) {
        if (exports != nullptr && local.kind == Kind::kInport) exports->inports.push_back(name);
        if (exports != nullptr && local.kind == Kind::kOutport) exports->outports.push_back(name);
      }
      stack_.pop_back();
      return scope;
    } catch (DiagramError& e) {
      e.locate_if_unlocated(SourceLocation{file, ""});
      throw;
    }
  }

  // The file's "plugins": each named relative to the file's folder (or found in
  // FLOTILLA_PLUGIN_PATH) and loaded before its blocks are made.
  void load_plugins(const Json& root, const std::string& file) {
    if (!root.contains("plugins")) return;
    const Json& names = array_at(root, "plugins", SourceLocation{file, ""});
    const std::string folder = std::filesystem::path(file).parent_path().string();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const SourceLocation entry{file, "/plugins/" + std::to_string(i)};
      if (!names[i].is_string())
        throw DiagramError(entry, "expected a plugin file name, got " + type_name(names[i]));
      try {
        const LoadedPlugin& plugin = load_plugin(find_plugin(names[i].get<std::string>(), folder));
        if (std::find(plugins_.begin(), plugins_.end(), plugin.path) == plugins_.end())
          plugins_.push_back(plugin.path);
      } catch (const DiagramError& e) {
        throw DiagramError(entry, e.what());
      }
    }
  }

  // Calls f(entry, pointer) for each entry of the array `key` of every fragment.
  template <class F>
  static void for_each_entry(const std::vector<Fragment>& fragments, const char* key,
                             const std::string& file, F f) {
    for (const auto& fragment : fragments) {
      if (!fragment.json->contains(key)) continue;
      const Json& entries = array_at(*fragment.json, key, SourceLocation{file, fragment.pointer});
      for (std::size_t i = 0; i < entries.size(); ++i)
        f(entries[i], fragment.pointer + "/" + key + "/" + std::to_string(i));
    }
  }

  void declare_block(FileContext& here, const Json& spec, const std::string& pointer) {
    const SourceLocation at{here.file, pointer};
    check_object(spec, at, "a block {\"name\", \"type\", \"params\"}",
                 {"name", "type", "params", "subsystem", "variants", "description", "comment",
                  "atol", "nonnegative", "zero_crossing_detection"});
    if (!spec.contains("name")) throw DiagramError(at, "missing \"name\"");
    const std::string name = string_at(spec, "name", at);
    if (!is_identifier(name))
      throw DiagramError(at / "/name", "block name '" + shown(name) +
                                           "' must be a letter or '_' followed by letters, "
                                           "digits or '_', at most 256 in all");
    if (auto it = here.locals.find(name); it != here.locals.end())
      throw DiagramError(at / "/name", "duplicate block name '" + shown(name) + "' (also at " +
                                           it->second.pointer + ")");
    const bool is_subsystem = spec.contains("subsystem");
    if (is_subsystem == spec.contains("type"))
      throw DiagramError(at, std::string("a block has either \"type\" (a block type) or "
                                         "\"subsystem\" (a diagram file), not ") +
                                 (is_subsystem ? "both" : "neither"));
    Json params = Json::object();
    if (spec.contains("params")) {
      if (!spec["params"].is_object())
        throw DiagramError(at / "/params",
                           "expected an object of parameters, got " + type_name(spec["params"]));
      params = here.scope.resolve(spec["params"], pointer + "/params");
    }
    LocalBlock local;
    local.pointer = pointer;
    if (is_subsystem && (spec.contains("atol") || spec.contains("nonnegative")))
      throw DiagramError(at / (spec.contains("atol") ? "/atol" : "/nonnegative"),
                         "\"atol\" and \"nonnegative\" apply to a block's own continuous "
                         "states: set them on the blocks inside the subsystem");
    if (is_subsystem && spec.contains("zero_crossing_detection"))
      throw DiagramError(at / "/zero_crossing_detection",
                         "\"zero_crossing_detection\" applies to a block's own zero crossings: "
                         "set it on the blocks inside the subsystem");
    if (is_subsystem)
      declare_subsystem(here, spec, at, name, params, local);
    else
      declare_typed(here, spec, at, name, std::move(params), local);
    here.locals.emplace(name, std::move(local));
  }

  // A subsystem instance: its file loaded with the parameters and variants it binds. An
  // error inside that file also says which instance, declared where, brought it in.
  void declare_subsystem(FileContext& here, const Json& spec, const SourceLocation& at,
                         const std::string& name, const Json& params, LocalBlock& local) {
    local.kind = Kind::kSubsystem;
    local.file = files_.subsystem_path(here.file, string_at(spec, "subsystem", at), at);
    const auto variants = variant_bindings(spec, at);
    const Json& sub_root = files_.document(local.file, &at);
    check_bindings(sub_root, local.file, params, variants, at);
    auto bound = params.get<std::map<std::string, Json>>();
    Exports exports;
    try {
      load_file(local.file, sub_root, here.prefix + name + "/", std::move(bound), {}, variants, &at,
                nullptr, &exports);
    } catch (DiagramError& e) {
      e.add_instance({here.prefix + name, at});
      throw;
    }
    local.inports = std::move(exports.inports);
    local.outports = std::move(exports.outports);
  }

  // A block of a registered type: an Inport or Outport (a port of the builder) or a leaf.
  void declare_typed(FileContext& here, const Json& spec, const SourceLocation& at,
                     const std::string& name, Json params, LocalBlock& local) {
    const std::string type = string_at(spec, "type", at);
    if (spec.contains("variants"))
      throw DiagramError(at / "/variants", "only a subsystem instance binds variants");
    const BlockType* block_type = Registry::global().find(type);
    if (block_type == nullptr)
      throw DiagramError(at / "/type", Registry::global().unknown_type_message(type));
    const std::string full = here.prefix + name;
    count_block(at, full);
    StateOptions state_options = state_options_of(here, spec, at);
    if ((type == "Inport" || type == "Outport") &&
        (!state_options.empty() || !state_options.zero_crossing_detection))
      throw DiagramError(at, "an " + type + " has no continuous state: \"atol\" and " +
                                 "\"nonnegative\" apply to blocks with continuous states");
    if (type == "Inport" || type == "Outport") {
      declare_port(*block_type, full, params, at, here.prefix, name);
      local.kind = type == "Inport" ? Kind::kInport : Kind::kOutport;
      return;
    }
    // The block is made with its file's parameters in scope (Fcn's expressions name them).
    const ParametersInScope in_scope([&scope = here.scope](const std::string& n) {
      return scope.declares(n) ? std::optional<Json>(scope.get(n)) : std::nullopt;
    });
    // Params and blocks locate their errors by pointer ("/blocks/3/params/gain: ...");
    // load_file locates them in this file.
    builder_.add(full,
                 Registry::global().make(
                     type, Params(with_file_paths(*block_type, std::move(params), here.file),
                                  at.pointer + "/params")),
                 at, type, std::move(state_options));
  }

  // The parameters with every one documented as a "file" (FromFile's data) made relative
  // to the folder of `file`, the diagram file that declares the block, as a subsystem file
  // or an $include is; an absolute path stays as it is.
  static Json with_file_paths(const BlockType& type, Json params, const std::string& file) {
    for (const ParamDoc& doc : type.params)
      if (doc.type == "file" && params.contains(doc.name) && params[doc.name].is_string() &&
          !params[doc.name].get<std::string>().empty())
        params[doc.name] = subsystem_file(file, params[doc.name].get<std::string>());
    return params;
  }

  // A block's "atol" (a number, or an array of one number per continuous state) and
  // "nonnegative" (a boolean), their expressions evaluated in the file's scope; the
  // builder checks them against the block's state count.
  static StateOptions state_options_of(FileContext& here, const Json& spec,
                                       const SourceLocation& at) {
    StateOptions options;
    if (spec.contains("atol")) {
      const Json atol = here.scope.resolve(spec["atol"], at.pointer + "/atol");
      const bool numbers =
          atol.is_array() && !atol.empty() &&
          std::all_of(atol.begin(), atol.end(), [](const Json& v) { return v.is_number(); });
      if (!atol.is_number() && !numbers)
        throw DiagramError(at / "/atol",
                           "expected a positive number or an array of them (one per continuous "
                           "state), got " +
                               type_name(atol));
      if (atol.is_number())
        options.absolute_tolerance = {atol.get<double>()};
      else
        for (const Json& v : atol) options.absolute_tolerance.push_back(v.get<double>());
    }
    if (spec.contains("nonnegative")) {
      const Json flag = here.scope.resolve(spec["nonnegative"], at.pointer + "/nonnegative");
      if (!flag.is_boolean())
        throw DiagramError(at / "/nonnegative", "expected true or false, got " + type_name(flag));
      options.nonnegative = flag.get<bool>();
    }
    if (spec.contains("zero_crossing_detection")) {
      const Json flag = here.scope.resolve(spec["zero_crossing_detection"],
                                           at.pointer + "/zero_crossing_detection");
      if (!flag.is_boolean())
        throw DiagramError(at / "/zero_crossing_detection",
                           "expected true or false, got " + type_name(flag));
      options.zero_crossing_detection = flag.get<bool>();
    }
    return options;
  }

  // Counts a block before it is made: the expansion of subsystem instances stops at the
  // limit instead of growing without bound (10 levels of 10 instances are 10^10 blocks).
  void count_block(const SourceLocation& at, const std::string& full) {
    if (++blocks_ <= options_.max_blocks) return;
    throw DiagramError(at,
                       "the diagram expands to more than " + std::to_string(options_.max_blocks) +
                           " blocks (block '" + full + "' is one too many); at most " +
                           std::to_string(options_.max_blocks) + " (raise it with --max-blocks N)");
  }

  void declare_port(const BlockType& type, const std::string& full, const Json& params,
                    const SourceLocation& at, const std::string& prefix, const std::string& name) {
    std::vector<std::string> takes;
    for (const auto& p : type.params) takes.push_back(p.name);
    for (const auto& [k, v] : params.items())
      if (std::find(takes.begin(), takes.end(), k) == takes.end())
        throw DiagramError(at / ("/params/" + k), "unknown parameter '" + k + "' for " + type.name +
                                                      " (it takes: " + join_or_none(takes) + ")");
    const auto width = Params(params, at.pointer + "/params").integer("width", 1);
    if (width < 1 || width > kMaxPortWidth)
      throw DiagramError(at / "/params/width",
                         "expected an integer from 1 to " + std::to_string(kMaxPortWidth));
    const bool input = type.name == "Inport";
    builder_.add_port(full, static_cast<int>(width), port_description(name, input, prefix), at);
  }

  void connect(FileContext& here, const Json& spec, const std::string& pointer) {
    const SourceLocation at{here.file, pointer};
    check_object(spec, at, "a connection {\"from\": \"block.port\", \"to\": \"block.port\"}",
                 {"from", "to", "comment"});
    if (!spec.contains("from") || !spec.contains("to"))
      throw DiagramError(at, "a connection needs \"from\" and \"to\"");
    const std::string from = string_at(spec, "from", at);
    const std::string src = resolve_endpoint(here.locals, from, true, {at, "/from"}, here.prefix);
    const auto connect_to = [&](const Json& target, std::string_view member) {
      builder_.connect(src,
                       resolve_endpoint(here.locals, target.get_ref<const std::string&>(), false,
                                        {at, member}, here.prefix),
                       at);
    };
    const Json& to = spec["to"];
    if (to.is_string()) return connect_to(to, "/to");
    if (!to.is_array() || to.empty())
      throw DiagramError(
          at / "/to", "expected \"block.port\" or a non-empty array of them, got " + type_name(to));
    for (std::size_t i = 0; i < to.size(); ++i)
      if (!to[i].is_string())
        throw DiagramError(at / ("/to/" + std::to_string(i)),
                           "expected \"block.port\", got " + type_name(to[i]));
    for (std::size_t i = 0; i < to.size(); ++i) connect_to(to[i], "/to/" + std::to_string(i));
  }

  static void read_log(const Json& log, const std::string& file, const LocalBlocks& locals,
                       LoadedDiagram& top) {
    if (!log.is_object())
      throw DiagramError(SourceLocation{file, "/log"},
                         "expected an object {column: \"block.port\"}, got " + type_name(log));
    for (const auto& [column, ref] : log.items()) {
      const SourceLocation at{file, "/log/" + column};
      if (!ref.is_string())
        throw DiagramError(at, "expected a signal reference \"block.port\", got " + type_name(ref));
      if (column.empty() || column.find_first_of(",\"\n\r") != std::string::npos)
        throw DiagramError(
            at, "a column name must be non-empty, without commas, quotes or line breaks");
      if (column == "time")
        throw DiagramError(at,
                           "the column 'time' is implied (signals.csv starts with it); "
                           "name this column otherwise");
      top.log.emplace_back(column, resolve_log_reference(locals, ref.get<std::string>(), at));
    }
  }

  // The "solver" section: its keys checked, its values resolved, SolverSettings made.
  static SolverSettings solver(const Json& root, const std::string& file, Scope& scope) {
    if (!root.contains("solver")) return {};
    check_object(
        root["solver"], SourceLocation{file, "/solver"}, "an object of solver settings",
        {"method", "linear_solver", "rtol", "atol", "max_step", "initial_step", "min_step",
         "max_steps", "rk4_step", "t_start", "t_final", "output_interval", "zero_crossing_control",
         "max_consecutive_zero_crossings", "zero_crossing_time_tolerance", "comment"});
    Json raw = root["solver"];
    raw.erase("comment");
    // Params locates its errors by pointer ("/solver/rtol: ..."); load_diagram adds the file.
    return solver_settings_from(Params(scope.resolve(raw, "/solver"), "/solver"));
  }

  const LoadOptions& options_;
  DiagramBuilder builder_;
  std::vector<std::string> stack_;           // the canonical paths of the files being loaded
  std::vector<std::string> plugins_;         // the plugins its files load, canonical, in order
  std::vector<ConditionResult> conditions_;  // every file's, as they load
  std::int64_t blocks_ = 0;                  // the blocks declared so far (count_block)
  VariantSelector variants_;
  FileCache own_files_;  // unless the options share one: each file read and checked once
  FileCache& files_;
};

}  // namespace

LoadedDiagram load_diagram_text(const std::string& text, const std::string& path,
                                const LoadOptions& options) {
  Loader loader(options);
  try {
    const Json root = parse_json_text(text, path);
    return loader.load(path, &root);
  } catch (DiagramError& e) {
    e.locate_if_unlocated(SourceLocation{path, ""});
    throw;
  }
}

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options) {
  Loader loader(options);
  try {
    return loader.load(find_diagram_file("", path, SourceLocation{path, ""}));
  } catch (DiagramError& e) {
    // Errors without a location (the builder's loops, Params of the solver) are the file's.
    e.locate_if_unlocated(SourceLocation{path, ""});
    throw;
  }
}

}  // namespace flotilla
