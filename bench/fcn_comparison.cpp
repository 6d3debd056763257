#include "bench/fcn_comparison.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>
#include <vector>

#include "bench/null_sink.hpp"
#include "bench/rhs_timing.hpp"
#include "bench/timing.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla::bench {

namespace {

struct Diagram {
  LoadedDiagram loaded;
  std::vector<double> wall;     // seconds per whole run
  std::vector<double> per_rhs;  // seconds per right-hand side
  RunStats stats;
};

bool measure(Diagram& d, const FcnComparisonOptions& options, std::ostream& out) {
  {
    Simulator sim(d.loaded.system, d.loaded.solver);
    CountingSink sink;
    const RunResult result = sim.run({}, sink);
    if (result.status != RunResult::Status::kCompleted) {
      out << "run failed: " << result.message << "\n";
      return false;
    }
    d.wall.push_back(result.stats.wall_seconds);
    d.stats = result.stats;
  }
  // The right-hand side alone, at the state after the first output interval.
  SolverSettings short_run = d.loaded.solver;
  short_run.final_time = short_run.start_time + short_run.output_interval;
  Simulator sim(d.loaded.system, short_run);
  CountingSink sink;
  sim.run({}, sink);
  d.per_rhs.push_back(seconds_per_rhs(sim, short_run.final_time, sim.state(), options.rhs_calls));
  return true;
}

void row(std::ostream& out, const char* label, double fcn, double blocks, const char* spec) {
  char a[32], b[32], line[160];
  std::snprintf(a, sizeof a, spec, fcn);
  std::snprintf(b, sizeof b, spec, blocks);
  std::snprintf(line, sizeof line, "| %-36s | %12s | %12s | %7.3f |\n", label, a, b,
                blocks > 0 ? fcn / blocks : 0.0);
  out << line;
}

}  // namespace

bool compare_fcn_with_blocks(const FcnComparisonOptions& options, std::ostream& out) {
  Diagram fcn{load_diagram(options.fcn_diagram), {}, {}, {}};
  Diagram blocks{load_diagram(options.blocks_diagram), {}, {}, {}};
  for (int r = 0; r < options.repeats; ++r)
    if (!measure(fcn, options, out) || !measure(blocks, options, out)) return false;
  out << "Fcn block against primitive blocks: " << options.fcn_diagram << " ("
      << fcn.loaded.system.blocks().size() << " blocks) and " << options.blocks_diagram << " ("
      << blocks.loaded.system.blocks().size() << " blocks), " << options.repeats
      << " timings of each, alternating; medians; " << options.rhs_calls
      << " right-hand sides per timing\n\n";
  out << "| quantity                             |          Fcn |       blocks |   ratio |\n";
  out << "|--------------------------------------|-------------:|-------------:|--------:|\n";
  row(out, "one right-hand side [ns]", 1e9 * median(fcn.per_rhs), 1e9 * median(blocks.per_rhs),
      "%.1f");
  row(out, "whole run, wall time [ms]", 1e3 * median(fcn.wall), 1e3 * median(blocks.wall), "%.2f");
  row(out, "steps", static_cast<double>(fcn.stats.steps), static_cast<double>(blocks.stats.steps),
      "%.0f");
  row(out, "right-hand sides (integrator)", static_cast<double>(fcn.stats.rhs_evaluations),
      static_cast<double>(blocks.stats.rhs_evaluations), "%.0f");
  out << "\nratio = Fcn / blocks (the right-hand side includes the two Integrators of both)\n";
  return true;
}

}  // namespace flotilla::bench
