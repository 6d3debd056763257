#pragma once
// Part 6 of the benchmark: the mass chain of N masses from small blocks
// (generators/mass_chain.hpp, `flotilla chain`): how loading, one right-hand side and one
// integrator step cost as the number of blocks grows.
#include <iosfwd>
#include <string>
#include <vector>

namespace flotilla::bench {

struct ChainScalingOptions {
  std::vector<int> masses = {10, 100, 1000, 10000};
  double t_final = 20.0;
  std::string mass_subsystem = "diagrams/examples/subsystems/chain_mass.json";
  std::string work_directory;  // where the generated diagrams go ("": a temporary directory)
  // Right-hand sides per timing: about rhs_calls_per_block * 10^4 / blocks.
  int rhs_calls_per_block = 2000;
  int repeats = 3;  // runs and right-hand side timings per N (the fastest is reported)
};

bool measure_chain_scaling(const ChainScalingOptions& options, std::ostream& out);

}  // namespace flotilla::bench
