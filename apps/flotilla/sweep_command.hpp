#pragma once
// `flotilla sweep SWEEP.json --out DIR`: every case of a sweep file (docs/sweeps.md), on
// one process or across the ranks of `mpirun -n K`.
#include <cstdint>
#include <optional>
#include <string>

#include "apps/flotilla/options.hpp"

namespace CLI {
class App;
}

namespace flotilla::cli {

struct SweepOptions {
  std::string file;
  std::string out = "out/sweep";
  std::optional<double> t_final;  // overrides the sweep file's (and the diagram's) horizon
  std::optional<int> seeds;       // overrides the number of seeds
  bool quiet = false;
  bool report = false;  // --report: DIR/report.html after the sweep
  LimitOptions limits;  // --max-hits, --max-rows, --max-log-bytes, as for run and compare
  std::int64_t max_blocks = kDefaultMaxBlocks;

  void add_to(CLI::App& app);
};

// Returns the exit code: 0 when the sweep ran (failed cases are recorded in cases.csv),
// 2 for a bad sweep file or diagram (the message names them).
int sweep_command(const SweepOptions& options);

}  // namespace flotilla::cli
