#include "bench/sweep_overhead.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <vector>

#include "bench/timing.hpp"
#include "framework/engine/csv_table.hpp"
#include "framework/engine/signal_sink.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/metrics.hpp"
#include "framework/studies/sweep_runner.hpp"
#include "framework/studies/sweep_spec.hpp"

namespace flotilla::bench {

namespace {

struct CaseTimes {
  std::vector<double> wall;  // the whole case
  std::vector<double> run;   // the simulator's run
  void add(double w, double r) {
    wall.push_back(w);
    run.push_back(r);
  }
  std::vector<double> overhead() const {
    std::vector<double> o;
    for (std::size_t i = 0; i < wall.size(); ++i) o.push_back(wall[i] - run[i]);
    return o;
  }
};

// One case as a sweep ran it before its builds were kept: load and build the diagram with
// the case's seed, a new Simulator, the run, the metrics.
bool run_rebuilt(const SweepSpec& spec, const SweepCase& c, CaseTimes& times, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  LoadOptions load;
  load.parameters[spec.seed_parameter] = Json(*c.seed);
  LoadedDiagram d = load_diagram(spec.diagram, load);
  SolverSettings settings = d.solver;
  spec.solver.apply_to(settings);
  Simulator sim(d.system, settings);
  MemorySink sink;
  const RunResult run = sim.run(resolve_log(d.system, d.log), sink);
  if (run.status != RunResult::Status::kCompleted) {
    out << "case " << c.index << " failed: " << run.message << "\n";
    return false;
  }
  compute_metrics(d.metrics, table_of(sink));
  times.add(seconds_since(start), run.stats.wall_seconds);
  return true;
}

std::string ms(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", 1e3 * seconds);
  return text;
}

std::string percent(double part, double whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * part / whole);
  return text;
}

}  // namespace

bool measure_sweep_overhead(const SweepOverheadOptions& options, std::ostream& out) {
  const std::filesystem::path diagram = std::filesystem::absolute(options.diagram);
  const Json sweep = {{"diagram", diagram.filename().string()},
                      {"seeds", {{"parameter", "seed"}, {"count", options.cases}, {"first", 1}}},
                      {"solver", {{"t_final", options.t_final}}}};
  const SweepSpec spec =
      load_sweep_text(sweep.dump(), (diagram.parent_path() / "bench_sweep.json").string());
  const std::vector<SweepCase> cases = expand_cases(spec);
  SweepRunner runner(spec, cases.front());
  CaseTimes kept, rebuilt;
  for (const SweepCase& c : cases) {
    const CaseResult r = runner.run(c);
    if (!r.completed) {
      out << "case " << c.index << " failed: " << r.message << "\n";
      return false;
    }
    kept.add(r.wall_seconds, r.run_seconds);
    if (!run_rebuilt(spec, c, rebuilt, out)) return false;
  }
  const double kept_overhead = median(kept.overhead());
  const double rebuilt_overhead = median(rebuilt.overhead());
  out << "A sweep's per-case overhead (everything but the simulator's run: loading, building, "
         "re-binding, metrics): "
      << cases.size() << " seeds of " << options.diagram << ", " << options.t_final
      << " s each, through the SweepRunner (kept builds) and each loaded, built and run on its "
         "own (rebuilt), alternating; medians [ms]\n\n"
      << "| cases run | case | run | overhead | overhead / case | overhead x |\n"
      << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  out << "| rebuilt | " << ms(median(rebuilt.wall)) << " | " << ms(median(rebuilt.run)) << " | "
      << ms(rebuilt_overhead) << " | " << percent(rebuilt_overhead, median(rebuilt.wall))
      << " | 1 |\n";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.2f", kept_overhead / rebuilt_overhead);
  out << "| kept (sweep) | " << ms(median(kept.wall)) << " | " << ms(median(kept.run)) << " | "
      << ms(kept_overhead) << " | " << percent(kept_overhead, median(kept.wall)) << " | " << ratio
      << " |\n";
  return true;
}

}  // namespace flotilla::bench
