#include "bench/chain_scaling.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "bench/null_sink.hpp"
#include "bench/rhs_timing.hpp"
#include "bench/timing.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "generators/mass_chain.hpp"

namespace flotilla::bench {

namespace {

struct ChainRow {
  int masses = 0;
  int blocks = 0;
  double load_seconds = 0.0;  // load and build the diagram (the file already written)
  double rhs_seconds = 0.0;   // one right-hand side
  RunStats stats;
  double step_seconds = 0.0;  // wall seconds of the run per integrator step
};

ChainRow measure(int masses, const ChainScalingOptions& options,
                 const std::filesystem::path& directory) {
  ChainRow r;
  r.masses = masses;
  generators::MassChainSpec spec;
  spec.masses = masses;
  spec.t_final = options.t_final;
  const auto file = directory / ("chain_" + std::to_string(masses) + ".json");
  generators::write_mass_chain(spec, options.mass_subsystem, file);
  const auto start = std::chrono::steady_clock::now();
  const LoadedDiagram diagram = load_diagram(file.string());
  r.load_seconds = seconds_since(start);
  r.blocks = static_cast<int>(diagram.system.blocks().size());
  Simulator sim(diagram.system, diagram.solver);
  // The fastest of the repeats: the machine's noise only ever adds time.
  for (int k = 0; k < options.repeats; ++k) {
    CountingSink sink;
    const RunResult result = sim.run(resolve_log(diagram.system, diagram.log), sink);
    if (result.status != RunResult::Status::kCompleted)
      throw Error("chain of " + std::to_string(masses) + ": the run failed: " + result.message);
    if (k == 0 || result.stats.wall_seconds < r.stats.wall_seconds) r.stats = result.stats;
  }
  r.step_seconds = r.stats.wall_seconds / static_cast<double>(std::max(1L, r.stats.steps));
  const int calls = std::max(20, static_cast<int>(1e4 * options.rhs_calls_per_block / r.blocks));
  for (int k = 0; k < options.repeats; ++k) {
    const double seconds = seconds_per_rhs(sim, options.t_final, sim.state(), calls);
    if (k == 0 || seconds < r.rhs_seconds) r.rhs_seconds = seconds;
  }
  return r;
}

// "value / previous" for the ratio columns; blank for the first row (nothing above).
std::string ratio(double value, const double* previous) {
  if (previous == nullptr || *previous <= 0.0) return "    ";
  char text[32];
  std::snprintf(text, sizeof text, "%4.1f", value / *previous);
  return text;
}

}  // namespace

bool measure_chain_scaling(const ChainScalingOptions& options, std::ostream& out) {
  const std::filesystem::path directory =
      work_directory(options.work_directory, "flotilla_bench_chain");
  std::vector<ChainRow> rows;
  for (int n : options.masses) {
    rows.push_back(measure(n, options, directory));
    std::fprintf(stderr, "chain: N = %d done in %.2f s\n", n, rows.back().stats.wall_seconds);
  }
  out << "Mass chains (`flotilla chain`: " << generators::kBlocksPerMass << " blocks per mass), "
      << options.t_final << " s each, bdf rtol 1e-6 atol 1e-8, klu; the fastest of "
      << options.repeats << " runs and of " << options.repeats
      << " timings of the right-hand side; x: the ratio to the row above\n\n";
  out << "|      N |  blocks | load [s] | steps | rhs | rhs (Jac.) | run [s] | us / step |    x | "
         "us / rhs |    x |\n";
  out << "|-------:|--------:|---------:|------:|----:|-----------:|--------:|----------:|-----:|"
         "---------:|-----:|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ChainRow& r = rows[i];
    const ChainRow* before = i > 0 ? &rows[i - 1] : nullptr;
    char line[320];
    std::snprintf(line, sizeof line,
                  "| %6d | %7d | %8.3f | %5ld | %3ld | %10ld | %7.3f | %9.1f | %s | %8.1f | "
                  "%s |\n",
                  r.masses, r.blocks, r.load_seconds, r.stats.steps, r.stats.rhs_evaluations,
                  r.stats.linear_rhs_evaluations, r.stats.wall_seconds, 1e6 * r.step_seconds,
                  ratio(r.step_seconds, before ? &before->step_seconds : nullptr).c_str(),
                  1e6 * r.rhs_seconds,
                  ratio(r.rhs_seconds, before ? &before->rhs_seconds : nullptr).c_str());
    out << line;
  }
  out << "\n(target: the cost per step grows by at most 12 for 10 times the masses)\n";
  return true;
}

}  // namespace flotilla::bench
