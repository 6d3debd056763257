#pragma once
// Part 1 of the benchmark: the five-vessel formation as a diagram against the hand-fused
// baseline (bench/baseline), both integrated by the same CVODE settings.
#include <iosfwd>
#include <string>

namespace flotilla::bench {

struct BaselineComparisonOptions {
  std::string diagram = "diagrams/paper/formation.json";
  std::string model = "models/cybership2.json";
  int repeats = 5;            // runs of each, alternating
  double t_final = 70.0;      // horizon of each run
  int rhs_calls = 20000;      // right-hand sides per timing of one evaluation
  std::string linear_solver;  // "" keeps the diagram file's
};

// Prints the table; returns false if a run failed.
bool compare_with_baseline(const BaselineComparisonOptions& options, std::ostream& out);

}  // namespace flotilla::bench
