#pragma once
// Runs the cases of a sweep. Every case builds the diagram's blocks again with its
// parameter values and seed, from the files as the first load read them (one FileCache for
// all the cases). For each choice of variants the System built for its first case and the
// Simulator made for it are kept: a later case's blocks move into that System
// (System::take_blocks_from) only if every block's structure is the same, and the
// Simulator re-binds to them (Simulator::rebind), so that the cases of one choice share
// one layout, execution order, sample times, buffers, Jacobian pattern and integrator
// (CVODE's memory, KLU's symbolic analysis) and differ only in parameters, seeds and
// initial states (a value that changes the structure fails its case). A case's numbers are
// those of a run of its own: they do not depend on the cases run before it.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/run_limits.hpp"
#include "framework/engine/run_stats.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/file_cache.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/sweep_spec.hpp"

namespace flotilla {

struct CaseResult {
  int index = 0;
  bool completed = false;
  std::string message;                                  // why the case failed
  std::vector<std::pair<std::string, double>> metrics;  // flattened: "wdot_L2[vessel 1]" -> value
  long steps = 0;
  double wall_seconds = 0.0;  // the whole case: loading, building, running, metrics
  double run_seconds = 0.0;   // the simulator's run (initialisation and integration)
  bool interrupted = false;   // stopped by RunOptions::interrupt: not a result (not sent)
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
  // What serves the cases of one choice of variants.
  struct KeptBuild {
    LoadedDiagram diagram;
    std::unique_ptr<Simulator> simulator;  // made at the first case that runs
  };
  LoadOptions options_for(const SweepCase& c);
  KeptBuild& built_for(const SweepCase& c, LoadedDiagram&& fresh);

  // How a setting of the sweep's "solver" (or --t-final) is named in messages.
  std::string sweep_setting(const std::string& key) const;

  const SweepSpec& spec_;
  RunLimits limits_;
  std::int64_t max_blocks_;
  FileCache files_;                         // every load's: each file read once
  std::map<std::string, KeptBuild> built_;  // by the case's variant choices
};

}  // namespace flotilla
