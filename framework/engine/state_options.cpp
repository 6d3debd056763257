#include "framework/engine/state_options.hpp"

#include <cmath>

#include "framework/engine/format.hpp"

namespace flotilla {

void check_state_options(const StateOptions& options, int state_size, const std::string& name,
                         const SourceLocation& origin) {
  if (options.empty()) return;
  if (state_size == 0)
    throw DiagramError(origin, "block '" + name +
                                   "' has no continuous state: \"atol\" and \"nonnegative\" "
                                   "apply to the continuous states of a block");
  const auto& atol = options.absolute_tolerance;
  if (!atol.empty() && atol.size() != 1 && atol.size() != static_cast<std::size_t>(state_size))
    throw DiagramError(origin / "/atol",
                       "block '" + name + "' has " + std::to_string(state_size) +
                           " continuous states: expected one absolute tolerance or " +
                           std::to_string(state_size) + ", got " + std::to_string(atol.size()));
  for (std::size_t i = 0; i < atol.size(); ++i)
    if (!std::isfinite(atol[i]) || atol[i] <= 0.0)
      throw DiagramError(origin / ("/atol" + (atol.size() > 1 ? "/" + std::to_string(i) : "")),
                         "block '" + name + "': an absolute tolerance must be positive and " +
                             "finite, got " + format_number(atol[i]));
}

}  // namespace flotilla
