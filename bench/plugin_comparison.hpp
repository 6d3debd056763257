#pragma once
// Part 4 of the benchmark: a block loaded from a plugin against the same block compiled
// in. A chain of first-order lags (tests/plugins/first_order_lag.hpp) is built twice, once
// of "PluginLag" from the test plugin (libflotilla_test_plugin.so) and once of
// "CompiledLag", the same class registered in this program; each right-hand side is timed.
#include <iosfwd>
#include <string>

namespace flotilla::bench {

struct PluginComparisonOptions {
  std::string plugin;      // the test plugin's file (default: the build's, from CMake)
  int lags = 200;          // blocks in each chain
  int repeats = 7;         // timings of each, alternating
  int rhs_calls = 200000;  // right-hand sides per timing
};

// Prints the table; returns false if a run failed.
bool compare_plugin_with_compiled(const PluginComparisonOptions& options, std::ostream& out);

}  // namespace flotilla::bench
