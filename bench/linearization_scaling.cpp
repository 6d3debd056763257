#include "bench/linearization_scaling.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "bench/rhs_timing.hpp"
#include "bench/timing.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/studies/linearization.hpp"
#include "framework/studies/spectrum.hpp"
#include "generators/formation.hpp"

namespace flotilla::bench {

namespace {

struct LinearizationRow {
  int vessels = 0;
  int states = 0;
  long nonzeros = 0;
  int groups = 0;
  long evaluations = 0;
  double differences_seconds = 0.0;
  double rhs_seconds = 0.0;  // one right-hand side, timed alone
  double spectrum_seconds = 0.0;
  int blocks = 0;
  int largest_block = 0;
};

}  // namespace

bool measure_linearization(const LinearizationScalingOptions& options, std::ostream& out) {
  const std::filesystem::path directory =
      work_directory(options.work_directory, "flotilla_bench_linearization");
  std::vector<LinearizationRow> rows;
  for (int n : options.vessels) {
    generators::FormationSpec spec;
    spec.vessels = n;
    const std::filesystem::path file = directory / ("formation_" + std::to_string(n) + ".json");
    generators::write_formation(spec, options.vessel_subsystem, file);
    const LoadedDiagram diagram = load_diagram(file.string());
    Simulator sim(diagram.system, diagram.solver);
    sim.initialize_at_start();
    LinearizationRow r;
    r.vessels = n;
    r.states = diagram.system.state_size();
    const std::vector<double> x = sim.state();
    r.rhs_seconds = seconds_per_rhs(sim, 0.0, x, 20);
    auto start = std::chrono::steady_clock::now();
    const Linearization lin = linearize(sim, diagram.system, 0.0, x, {});
    r.differences_seconds = seconds_since(start);
    r.nonzeros = lin.a.nonZeros();
    r.groups = lin.column_groups;
    r.evaluations = lin.evaluations;
    start = std::chrono::steady_clock::now();
    const Spectrum s = spectrum(lin.a);
    r.spectrum_seconds = seconds_since(start);
    r.blocks = s.blocks;
    r.largest_block = s.largest_block;
    rows.push_back(r);
    std::fprintf(stderr, "linearization: N = %d done in %.1f s\n", n,
                 r.differences_seconds + r.spectrum_seconds);
  }
  out << "Linearizing PNDSC formations at their initial state (tree graph; `flotilla "
         "linearize`): A by central differences over the column groups of the derived "
         "pattern, the spectrum by strongly connected blocks\n\n";
  out << "|     N |  states |  A nonzeros | groups | evaluations | differences [s] | per "
         "evaluation / rhs | blocks | largest | spectrum [s] |\n";
  out << "|------:|--------:|------------:|-------:|------------:|----------------:|--------"
         "-------------:|-------:|--------:|-------------:|\n";
  for (const LinearizationRow& r : rows) {
    char line[320];
    const double per_evaluation = r.differences_seconds / static_cast<double>(r.evaluations);
    std::snprintf(line, sizeof line,
                  "| %5d | %7d | %11ld | %6d | %11ld | %15.3f | %20.2f | %6d | %7d | %12.3f |\n",
                  r.vessels, r.states, r.nonzeros, r.groups, r.evaluations, r.differences_seconds,
                  per_evaluation / r.rhs_seconds, r.blocks, r.largest_block, r.spectrum_seconds);
    out << line;
  }
  return true;
}

}  // namespace flotilla::bench
