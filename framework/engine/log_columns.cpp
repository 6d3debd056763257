#include "framework/engine/log_columns.hpp"

namespace flotilla {

std::vector<LogColumn> resolve_log(const System& system,
                                   const std::vector<std::pair<std::string, std::string>>& log) {
  std::vector<LogColumn> columns;
  for (const auto& [name, reference] : log) {
    const SignalSlice slice = system.signal(reference);
    if (slice.width == 1) {
      columns.push_back({name, slice.offset});
    } else {
      for (int i = 0; i < slice.width; ++i)
        columns.push_back({name + "[" + std::to_string(i) + "]", slice.offset + i});
    }
  }
  return columns;
}

}  // namespace flotilla
