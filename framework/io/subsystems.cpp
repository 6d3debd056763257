#include "framework/io/subsystems.hpp"

#include <algorithm>
#include <filesystem>

#include "framework/engine/format.hpp"
#include "framework/io/json_shape.hpp"
#include "framework/io/parameter_scope.hpp"

namespace flotilla {

namespace {

using Kind = LocalBlock::Kind;

// Splits "a.p" into ("a", "p"); "a" alone into ("a", "").
std::pair<std::string, std::string> split(const std::string& ref) {
  const auto dot = ref.find('.');
  if (dot == std::string::npos) return {ref, ""};
  return {ref.substr(0, dot), ref.substr(dot + 1)};
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// An exported port of a subsystem instance, as a source (one of its outputs) or not.
std::string subsystem_port(const LocalBlock& local, const std::string& block,
                           const std::string& port, const std::string& ref, bool source,
                           const EndpointAt& at, const std::string& prefix) {
  const auto& ports = source ? local.outports : local.inports;
  const auto& other = source ? local.inports : local.outports;
  std::string p = port;
  if (p.empty() && ports.size() == 1) p = ports[0];
  if (!contains(ports, p)) {
    const bool wrong_direction = contains(other, p);
    throw DiagramError(
        at.location(),
        (wrong_direction ? "'" + ref + "' is an " + (source ? "input" : "output") +
                               " of subsystem '" + block + "'; "
                         : "subsystem '" + block + "' (" + local.file + ") has no " +
                               (source ? "output" : "input") + " port '" + p + "'; ") +
            "its " + (source ? "outputs" : "inputs") + ": " + join_or_none(ports));
  }
  return prefix + block + "/" + p + (source ? ".y" : ".u");
}

}  // namespace

std::string resolve_endpoint(const LocalBlocks& locals, const std::string& ref, bool source,
                             const EndpointAt& at, const std::string& prefix) {
  const auto [block, port] = split(ref);
  auto it = locals.find(block);
  if (it == locals.end()) {
    std::vector<std::string> known;
    for (const auto& [k, v] : locals) known.push_back(k);
    throw DiagramError(at.location(), "unknown block '" + shown(block) + "' in '" + shown(ref) +
                                          "' (blocks here: " + join_or_none(known) + ")");
  }
  const LocalBlock& local = it->second;
  switch (local.kind) {
    case Kind::kLeaf:
      return prefix + ref;
    case Kind::kInport:
      if (!source)
        throw DiagramError(
            at.location(),
            "'" + ref + "' is an Inport: inside its diagram it is a source, not a destination");
      if (!port.empty() && port != "y")
        throw DiagramError(at.location(),
                           "Inport '" + block + "' has one output; write '" + block + "'");
      return prefix + block + ".y";
    case Kind::kOutport:
      if (source)
        throw DiagramError(
            at.location(),
            "'" + ref + "' is an Outport: inside its diagram it is a destination, not a source");
      if (!port.empty() && port != "u")
        throw DiagramError(at.location(),
                           "Outport '" + block + "' has one input; write '" + block + "'");
      return prefix + block + ".u";
    case Kind::kSubsystem:
      return subsystem_port(local, block, port, ref, source, at, prefix);
  }
  return {};
}

std::string resolve_log_reference(const LocalBlocks& locals, const std::string& ref,
                                  const SourceLocation& at) {
  std::string base = ref, index;
  if (auto open = ref.find('['); open != std::string::npos) {
    base = ref.substr(0, open);
    index = ref.substr(open);
  }
  if (base.find('/') != std::string::npos) return ref;  // a flattened path inside a subsystem
  const auto [block, port] = split(base);
  auto it = locals.find(block);
  if (it == locals.end()) return ref;  // reported by the System with its known names
  const LocalBlock& local = it->second;
  if (local.kind == Kind::kSubsystem) {
    std::string p = port;
    if (p.empty() && local.outports.size() == 1) p = local.outports[0];
    if (!contains(local.outports, p))
      throw DiagramError(at, "subsystem '" + block + "' has no output port '" + p +
                                 "' (its outputs: " + join_or_none(local.outports) + ")");
    return block + "/" + p + ".y" + index;
  }
  if (local.kind == Kind::kInport || local.kind == Kind::kOutport) {
    if (!port.empty() && port != "y")
      throw DiagramError(at, "'" + block + "' is an " +
                                 (local.kind == Kind::kInport ? "Inport" : "Outport") +
                                 " with one signal; write '" + block + "'");
    return block + ".y" + index;
  }
  return ref;
}

std::string subsystem_file(const std::string& including_file, const std::string& relative) {
  namespace fs = std::filesystem;
  return (fs::path(including_file).parent_path() / relative).lexically_normal().string();
}

std::map<std::string, std::string> variant_bindings(const Json& instance,
                                                    const SourceLocation& at) {
  std::map<std::string, std::string> out;
  if (!instance.contains("variants")) return out;
  const Json& v = instance["variants"];
  if (!v.is_object())
    throw DiagramError(at / "/variants", "expected {variant: choice}, got " + type_name(v));
  for (const auto& [k, c] : v.items()) {
    if (!c.is_string())
      throw DiagramError(at / ("/variants/" + k), "expected a choice name, got " + type_name(c));
    out[k] = c.get<std::string>();
  }
  return out;
}

void check_bindings(const Json& root, const std::string& file, const Json& parameters,
                    const std::map<std::string, std::string>& variants, const SourceLocation& at) {
  const auto declared = declared_parameter_names(root);
  for (const auto& [k, value] : parameters.items())
    if (!contains(declared, k))
      throw DiagramError(at / ("/params/" + k),
                         "subsystem '" + file + "' has no parameter '" + shown(k) +
                             "' (its parameters: " + join_or_none(declared) + ")");
  for (const auto& [k, c] : variants)
    if (!root.contains("variants") || !root["variants"].is_object() ||
        !root["variants"].contains(k))
      throw DiagramError(at / ("/variants/" + k),
                         "subsystem '" + file + "' has no variant '" + k + "'");
}

std::string port_description(const std::string& name, bool input, const std::string& prefix) {
  const std::string owner = prefix.empty()
                                ? "the top-level diagram"
                                : "subsystem '" + prefix.substr(0, prefix.size() - 1) + "'";
  std::string description =
      std::string(input ? "input" : "output") + " port '" + name + "' of " + owner;
  if (prefix.empty() && input)
    description +=
        " (an Inport exports an input of a subsystem file; in the diagram that is "
        "run, nothing drives it)";
  return description;
}

}  // namespace flotilla
