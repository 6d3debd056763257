#pragma once
// Runs one diagram once per choice of a variant and compares them: each run into
// DIR/<choice>/ (signals.csv, run.json, metrics.json), a side-by-side table of the
// metrics in DIR/comparison.md (and DIR/comparison.json), and the diagram's figures for
// that variant in DIR/figures/.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "framework/engine/run_limits.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla {

struct ComparisonRequest {
  std::string diagram;
  std::string variant;               // the variant compared
  std::vector<std::string> choices;  // its choices, in table order
  LoadOptions fixed;                 // other variants and parameters, the same for every run
  std::function<void(SolverSettings&)> adjust_solver;  // command-line overrides, if any
  std::string directory;
  bool figures = true;
  std::function<RunOptions(const std::string& choice, const SolverSettings&)> run_options;
  RunLimits limits;  // checked for every choice before any runs (run_directory.hpp)
};

struct ComparisonResult {
  std::map<std::string, RunResult> runs;
  std::map<std::string, Json> metrics;
  std::string table_path;
  std::vector<std::string> figure_paths;
  bool all_completed = true;
};

// Throws DiagramError for an unknown variant or choice or a run beyond the limits (before
// running anything), and
// Error when figures cannot be drawn; a failed run is reported in the result.
ComparisonResult run_comparison(const ComparisonRequest& request);

// The markdown table of metrics, one column per choice (and their ratio for two).
std::string comparison_table(const std::vector<MetricSpec>& specs,
                             const std::vector<std::string>& choices,
                             const std::map<std::string, Json>& metrics);

}  // namespace flotilla
