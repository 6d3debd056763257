#pragma once
// The columns of a run's log: each a name and the signal-buffer element it reads.
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/system.hpp"

namespace flotilla {

struct LogColumn {
  std::string name;
  int offset = 0;  // into the signal buffer
};

// Resolves {column name -> signal reference} (e.g. "x" -> "plant.y[0]"); a signal of
// width n > 1 gives columns name[0] ... name[n-1].
std::vector<LogColumn> resolve_log(const System& system,
                                   const std::vector<std::pair<std::string, std::string>>& log);

}  // namespace flotilla
