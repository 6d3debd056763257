#include "framework/io/variants.hpp"

#include "framework/engine/format.hpp"
#include "framework/io/json_shape.hpp"

namespace flotilla {

namespace {

const char* const kChoiceShape = "a choice {\"blocks\", \"connections\"}";

}  // namespace

std::vector<Fragment> VariantSelector::fragments(const Json& root, const std::string& file,
                                                 const std::string& prefix,
                                                 const std::map<std::string, std::string>& bindings,
                                                 const SourceLocation& bound_at) {
  std::vector<Fragment> fragments{{&root, ""}};
  if (!root.contains("variants")) return fragments;
  const Json& variants = root["variants"];
  if (!variants.is_object())
    throw DiagramError(SourceLocation{file, "/variants"},
                       "expected an object of variants, got " + type_name(variants));
  for (const auto& [name, spec] : variants.items()) {
    const SourceLocation at{file, "/variants/" + name};
    if (!is_identifier(name))
      throw DiagramError(at, "variant name '" + shown(name) +
                                 "' must be a letter or '_' followed by letters, digits or '_', "
                                 "at most 256 in all");
    const std::vector<std::string> choices = check_variant(spec, at);
    const std::string full = prefix + name;
    const std::string choice = choose(spec, name, full, choices, at, bindings, bound_at);
    chosen_.push_back({full, name, choice, choices, at.text()});
    const SourceLocation choice_at = at / ("/choices/" + choice);
    check_object(spec["choices"][choice], choice_at, kChoiceShape,
                 {"blocks", "connections", "description"});
    fragments.push_back({&spec["choices"][choice], choice_at.pointer});
  }
  return fragments;
}

std::vector<std::string> VariantSelector::check_variant(const Json& spec,
                                                        const SourceLocation& at) {
  check_object(spec, at, "a variant {\"default\", \"choices\"}",
               {"default", "choices", "description"});
  if (!spec.contains("choices") || !spec["choices"].is_object() || spec["choices"].empty())
    throw DiagramError(at / "/choices", "expected an object of named choices");
  std::vector<std::string> choices;
  for (const auto& [c, fragment] : spec["choices"].items()) {
    choices.push_back(c);
    const SourceLocation choice_at = at / ("/choices/" + c);
    check_object(fragment, choice_at, kChoiceShape, {"blocks", "connections", "description"});
    for (const char* key : {"blocks", "connections"})
      if (fragment.contains(key)) array_at(fragment, key, choice_at);
  }
  if (spec.contains("default") && !spec["choices"].contains(string_at(spec, "default", at)))
    throw DiagramError(at / "/default", "no choice '" + spec["default"].get<std::string>() +
                                            "' (choices: " + join_or_none(choices) + ")");
  return choices;
}

std::string VariantSelector::choose(const Json& spec, const std::string& name,
                                    const std::string& full,
                                    const std::vector<std::string>& choices,
                                    const SourceLocation& at,
                                    const std::map<std::string, std::string>& bindings,
                                    const SourceLocation& bound_at) {
  std::string choice;
  std::string source;  // where the choice was made, for an error
  if (spec.contains("default")) {
    choice = string_at(spec, "default", at);
    source = (at / "/default").text();
  }
  if (auto it = bindings.find(name); it != bindings.end()) {
    choice = it->second;
    source = "the binding at " + (bound_at / ("/variants/" + name)).text();
  }
  for (const std::string& key : {name, full})
    if (auto it = overrides_.find(key); it != overrides_.end()) {
      choice = it->second;
      source = variant_override_text(style_, key, choice);
      used_overrides_.insert(key);
    }
  if (choice.empty())
    throw DiagramError(
        at, "no \"default\" and no choice given (choices: " + join_or_none(choices) + ")");
  if (!spec["choices"].contains(choice))
    throw DiagramError(
        at, source + ": no choice '" + choice + "' (choices: " + join_or_none(choices) + ")");
  return choice;
}

void VariantSelector::check_overrides_used(const std::string& file) const {
  for (const auto& [name, choice] : overrides_) {
    if (used_overrides_.count(name)) continue;
    std::vector<std::string> known;
    for (const auto& v : chosen_)
      known.push_back(v.path + " (" + join_or_none(v.choices, "|") + ")");
    throw DiagramError(SourceLocation{file, ""}, variant_override_text(style_, name, choice) +
                                                     ": the diagram has no variant '" + name +
                                                     "' (its variants: " + join_or_none(known) +
                                                     ")");
  }
}

}  // namespace flotilla
