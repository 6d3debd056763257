#pragma once
// Runs the cases of a sweep. Every case loads and builds the diagram again with its
// parameter values and seed; for each choice of variants the System built for its first
// case is kept, and a later case's blocks move into it (System::take_blocks_from) only if
// every block's structure is the same, so that the cases of one choice share one layout,
// execution order and sample times and differ only in parameters, seeds and initial
// states (a value that changes the structure fails its case). Each case runs in a
// Simulator of its own (its own buffers and Jacobian pattern).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/run_limits.hpp"
#include "framework/engine/run_stats.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/sweep_spec.hpp"

namespace flotilla {

struct CaseResult {
  int index = 0;
  bool completed = false;
  std::string message;                                  // why the case failed
  std::vector<std::pair<std::string, double>> metrics;  // flattened: "wdot_L2[vessel 1]" -> value
  long steps = 0;
  double wall_seconds = 0.0;
  bool interrupted = false;  // stopped by RunOptions::interrupt: not a result (not sent)
};

// For sending results between MPI ranks.
Json to_json(const CaseResult& result);
CaseResult case_result_from_json(const Json& json);

class SweepRunner {
 public:
  // Checks the sweep against the diagram (with the first case's variant choices and its
  // own parameter values): its variants, choices, parameters and metrics exist. Throws
  // DiagramError if not, or if its run would exceed `limits` (a case whose own values
  // exceed them fails). `max_blocks`: LoadOptions::max_blocks of every case.
  SweepRunner(const SweepSpec& spec, const SweepCase& first_case, const RunLimits& limits = {},
              std::int64_t max_blocks = kDefaultMaxBlocks);

  // Runs one case. Never throws for a case's own failure (a solver failure, parameters
  // that change the structure, a metric that cannot be computed): the result says why.
  // `options.interrupt` stops the case's run (the result is then `interrupted`).
  CaseResult run(const SweepCase& c, const RunOptions& options = {});

 private:
  LoadOptions options_for(const SweepCase& c) const;
  LoadedDiagram& built_for(const SweepCase& c, LoadedDiagram&& fresh);

  // How a setting of the sweep's "solver" (or --t-final) is named in messages.
  std::string sweep_setting(const std::string& key) const;

  const SweepSpec& spec_;
  RunLimits limits_;
  std::int64_t max_blocks_;
  std::map<std::string, LoadedDiagram> built_;  // by the case's variant choices
};

}  // namespace flotilla
