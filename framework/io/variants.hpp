#pragma once
// A diagram file's variants (its "variants" section): each is a set of named choices,
// fragments of blocks and connections of which one is active. The active choice is, from
// the strongest: --variant (by name or by path), the binding of the subsystem instance
// that brought the file in, the variant's "default".
#include <map>
#include <set>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

// Blocks and connections of a file: the file itself, or the active choice of a variant.
struct Fragment {
  const Json* json;
  std::string pointer;  // JSON pointer of the fragment ("" for the file itself)
};

// Chooses the variants of every file of a diagram, and remembers them.
class VariantSelector {
 public:
  // `overrides`: the choices given on the command line (LoadOptions::variants).
  VariantSelector(const std::map<std::string, std::string>& overrides, OverrideStyle style)
      : overrides_(overrides), style_(style) {}

  // The fragments of `root` (a diagram file) to load: the file itself, then the active
  // choice of each of its variants. `prefix` is the instance path ("vessel1/", "" at top);
  // `bindings` the choices its instance binds, declared at `bound_at` (the instance).
  std::vector<Fragment> fragments(const Json& root, const std::string& file,
                                  const std::string& prefix,
                                  const std::map<std::string, std::string>& bindings,
                                  const SourceLocation& bound_at);

  // Every choice given must name a variant of the diagram (once all files are loaded).
  void check_overrides_used(const std::string& file) const;

  // Every active variant, in file order.
  const std::vector<VariantInfo>& chosen() const { return chosen_; }

 private:
  // The names of the variant's choices; checks its structure.
  std::vector<std::string> check_variant(const Json& spec, const SourceLocation& at);
  // The active choice of the variant `name` declared at `at`, by precedence.
  std::string choose(const Json& spec, const std::string& name, const std::string& full,
                     const std::vector<std::string>& choices, const SourceLocation& at,
                     const std::map<std::string, std::string>& bindings,
                     const SourceLocation& bound_at);

  const std::map<std::string, std::string>& overrides_;
  OverrideStyle style_;
  std::set<std::string> used_overrides_;
  std::vector<VariantInfo> chosen_;
};

}  // namespace flotilla
