#include "bench/baseline_comparison.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "bench/baseline/formation_baseline.hpp"
#include "bench/null_sink.hpp"
#include "bench/timing.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla::bench {

namespace {

struct Measured {
  std::vector<double> wall;
  std::vector<double> per_rhs;  // seconds per isolated evaluation
  RunStats stats;               // of the last run (the counters are the same every run)
};

// Seconds per call of `rhs` at x, over `calls` calls.
template <typename Rhs>
double time_rhs(Rhs&& rhs, std::vector<double> x, int calls) {
  std::vector<double> xdot(x.size());
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) {
    x[k % x.size()] += 1e-12;  // a changing state: nothing can be hoisted out of the loop
    rhs(x.data(), xdot.data());
  }
  return seconds_since(start) / calls;
}

std::string format(const char* spec, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, spec, v);
  return buffer;
}

void row(std::ostream& out, const char* label, double diagram, double baseline, const char* spec,
         bool ratio) {
  char line[160];
  std::snprintf(line, sizeof line, "| %-44s | %12s | %12s | %8s |\n", label,
                format(spec, diagram).c_str(), format(spec, baseline).c_str(),
                ratio && baseline > 0 ? format("%.3f", diagram / baseline).c_str() : "");
  out << line;
}

long all_rhs(const RunStats& s) {
  return s.rhs_evaluations + s.linear_rhs_evaluations;
}

}  // namespace

bool compare_with_baseline(const BaselineComparisonOptions& options, std::ostream& out) {
  const LoadedDiagram diagram = load_diagram(options.diagram);
  SolverSettings settings = diagram.solver;
  settings.final_time = options.t_final;
  if (!options.linear_solver.empty())
    settings.linear_solver = parse_linear_solver(options.linear_solver);
  FormationBaseline baseline(options.model);
  if (baseline.state_size() != diagram.system.state_size()) {
    out << "the baseline has " << baseline.state_size() << " states, the diagram "
        << diagram.system.state_size() << "\n";
    return false;
  }

  Measured d, b;
  for (int r = 0; r < options.repeats; ++r) {
    {
      Simulator sim(diagram.system, settings);
      CountingSink sink;
      const RunResult result = sim.run({}, sink);
      if (result.status != RunResult::Status::kCompleted) {
        out << "diagram run failed: " << result.message << "\n";
        return false;
      }
      d.wall.push_back(result.stats.wall_seconds);
      d.stats = result.stats;
    }
    {
      FormationBaseline fused(options.model);
      b.stats = fused.run(settings);
      b.wall.push_back(b.stats.wall_seconds);
    }
    // One evaluation, isolated: the diagram at its state after one output interval (its
    // held discrete outputs set), the baseline at its initial state.
    {
      SolverSettings short_run = settings;
      short_run.final_time = settings.start_time + settings.output_interval;
      Simulator sim(diagram.system, short_run);
      CountingSink sink;
      sim.run({}, sink);
      d.per_rhs.push_back(time_rhs(
          [&](const double* x, double* xdot) { sim.evaluate_rhs(short_run.final_time, x, xdot); },
          sim.state(), options.rhs_calls));
      FormationBaseline fused(options.model);
      b.per_rhs.push_back(
          time_rhs([&](const double* x, double* xdot) { fused.rhs(settings.start_time, x, xdot); },
                   fused.initial_state(), options.rhs_calls));
    }
  }

  const double d_wall = median(d.wall), b_wall = median(b.wall);
  out << "Five-vessel PNDSC formation (" << options.diagram << "), " << diagram.system.state_size()
      << " states, " << settings.final_time << " s, bdf with linear solver "
      << d.stats.linear_solver << ", rtol " << settings.relative_tolerance << ", atol "
      << settings.absolute_tolerance << "; " << options.repeats
      << " runs of each, alternating; medians\n\n";
  out << "| quantity                                     |      diagram |     baseline | "
         "   ratio |\n";
  out << "|----------------------------------------------|-------------:|-------------:|-------"
         "--:|\n";
  row(out, "wall time [s]", d_wall, b_wall, "%.3f", true);
  row(out, "steps", d.stats.steps, b.stats.steps, "%.0f", false);
  row(out, "right-hand sides (integrator)", d.stats.rhs_evaluations, b.stats.rhs_evaluations,
      "%.0f", false);
  row(out, "right-hand sides (Jacobian or Jv)", d.stats.linear_rhs_evaluations,
      b.stats.linear_rhs_evaluations, "%.0f", false);
  row(out, "Jacobian evaluations", d.stats.jacobian_evaluations, b.stats.jacobian_evaluations,
      "%.0f", false);
  row(out, "Krylov iterations", d.stats.linear_iterations, b.stats.linear_iterations, "%.0f",
      false);
  row(out, "linear solver setups", d.stats.linear_setups, b.stats.linear_setups, "%.0f", false);
  row(out, "wall time per right-hand side in the run [us]",
      1e6 * d_wall / static_cast<double>(all_rhs(d.stats)),
      1e6 * b_wall / static_cast<double>(all_rhs(b.stats)), "%.2f", true);
  row(out, "one right-hand side, isolated [us]", 1e6 * median(d.per_rhs), 1e6 * median(b.per_rhs),
      "%.3f", true);
  out << "\nratio = diagram / baseline (target: within 1.2 per evaluation and in total)\n";
  return true;
}

}  // namespace flotilla::bench
