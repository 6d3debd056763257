#pragma once
// Part 2 of the benchmark: PNDSC formations of N vessels (generators/formation.hpp), the
// cost per vessel per simulated second as N grows.
#include <iosfwd>
#include <string>
#include <vector>

namespace flotilla::bench {

struct ScalingOptions {
  std::vector<int> vessels = {5, 50, 200, 1000};
  double t_final = 10.0;  // the same horizon for every N
  std::string linear_solver = "auto";
  std::string topology = "tree";
  std::string vessel_subsystem = "diagrams/paper/subsystems/vessel.json";
  std::string work_directory;  // where the generated diagrams go ("" : a temporary directory)
};

bool measure_scaling(const ScalingOptions& options, std::ostream& out);

}  // namespace flotilla::bench
