#pragma once
// Part 7 of the benchmark: what a sweep's case costs besides its run. The cases of a sweep
// of seeds over the five-vessel formation on a short horizon, run by the SweepRunner (the
// diagram's files read once, the System, the Simulator and its integrator kept per choice
// of variants, each case's blocks built and re-bound), against the same cases each loaded,
// built and run in a Simulator of their own; alternating, medians.
#include <iosfwd>
#include <string>

namespace flotilla::bench {

struct SweepOverheadOptions {
  std::string diagram = "diagrams/paper/formation.json";
  int cases = 11;        // seeds 1..cases (the first case of the runner builds what it keeps)
  double t_final = 1.0;  // each case's horizon [s]
};

// Prints the table; returns false if a case failed.
bool measure_sweep_overhead(const SweepOverheadOptions& options, std::ostream& out);

}  // namespace flotilla::bench
