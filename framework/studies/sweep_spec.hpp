#pragma once
// A sweep file (docs/sweeps.md): a diagram, the variant choices, the parameters to vary,
// Monte Carlo seeds and the metrics to collect; and the cases it expands to.
//
//   {
//     "diagram": "../formation.json",
//     "variants": {"adaptation": ["pndsc", "ndsc"]},
//     "parameters": {"Gamma": {"from": 100, "to": 100000, "count": 4, "scale": "log"},
//                    "h1_scale": [0, 0.5, 1]},
//     "seeds": {"parameter": "seed", "count": 20, "first": 1},
//     "solver": {"t_final": 30},
//     "metrics": ["wdot_L2", "z1_final"]
//   }
//
// Cases are the grid of every variant choice, every parameter value and every seed:
// variants outermost (in file order), then parameters (the last one fastest), then seeds.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/params.hpp"
#include "framework/engine/solver_overrides.hpp"

namespace flotilla {

struct SweepAxis {
  std::string name;
  std::vector<Json> values;
};

// The sweep file's "solver" section: overrides of every case's diagram settings (no
// rk4_step: a sweep file does not take it).
using SweepSolver = SolverOverrides;

struct SweepSpec {
  std::string file;         // the sweep file
  std::string diagram;      // the diagram's path (relative to the sweep file, resolved)
  std::string description;  // free text
  std::vector<std::pair<std::string, std::vector<std::string>>> variants;  // name -> choices
  std::vector<SweepAxis> parameters;
  std::string seed_parameter = "seed";
  int seed_count = 0;  // 0: no seed axis (the diagram's own seed)
  std::int64_t first_seed = 1;
  std::vector<std::string> metrics;  // the diagram's metrics to collect; empty: all of them
  SweepSolver solver;
  // Overrides given on the command line (`flotilla sweep --t-final`), applied after the
  // file's "solver"; a bad value is blamed on the option, not on the file.
  SolverOverrides command_line;
};

// Reads and checks a sweep file; throws DiagramError naming the file, the JSON path and
// what was expected. The diagram itself is checked when the first case loads it.
SweepSpec load_sweep(const std::string& path);
// The same from the sweep's JSON text, as if it were the file `path` (which need not
// exist; the diagram is found relative to its folder).
SweepSpec load_sweep_text(const std::string& text, const std::string& path);

struct SweepCase {
  int index = 0;
  std::vector<std::pair<std::string, std::string>> variants;  // name -> choice
  std::vector<std::pair<std::string, Json>> parameters;       // name -> value
  std::optional<std::int64_t> seed;  // the value of the spec's seed_parameter, if swept
  // The settings that identify the case's group (its variants and parameters, not the
  // seed), as text: "adaptation=pndsc Gamma=1000".
  std::string group_key() const;
};

std::vector<SweepCase> expand_cases(const SweepSpec& spec);

// A swept value as group keys and cases.csv write it: a number in shortest round-trip
// form, a string as it is, anything else as JSON.
std::string sweep_value_text(const Json& value);

// Hard limit on the number of cases (a typo such as "count": 1e9 must not hang).
inline constexpr long kMaxSweepCases = 1000000;

}  // namespace flotilla
