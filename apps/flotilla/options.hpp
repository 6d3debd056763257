#pragma once
// The options of the commands: those shared by the commands that load a diagram, and
// those of `flotilla formation`.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/run_limits.hpp"
#include "framework/engine/solver_overrides.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/io/json_loader.hpp"
#include "generators/formation.hpp"

namespace flotilla::cli {

// Checks an option's value as a number before CLI11 converts it: an empty value, text that
// is not a number and a number beyond a double's range (1e400) are refused, naming the
// option; nan and inf pass, for the solver's checks to name.
CLI::Validator number_text();

struct DiagramOptions {
  std::string diagram;
  std::vector<std::string> variants;    // name=choice
  std::vector<std::string> parameters;  // name=value
  std::int64_t max_blocks = kDefaultMaxBlocks;

  void add_to(CLI::App& app);
  LoadOptions load_options() const;  // throws DiagramError for a malformed k=v
};

// --max-hits, --max-rows, --max-log-bytes: the limits of `run`, `compare` and `sweep`
// (framework/engine/run_limits.hpp).
struct LimitOptions {
  RunLimits limits;

  void add_to(CLI::App& app);
};

// --solver, --rtol, ...: the solver overrides of `run` and `compare`.
struct SolverOptions {
  SolverOverrides overrides;

  void add_to(CLI::App& app);
  void apply(SolverSettings& settings) const;  // throws DiagramError for bad values
};

// The options of `flotilla formation` (docs/formations.md).
struct FormationOptions {
  int vessels = 0;
  std::string topology = "tree";
  std::string layout = "circle";
  std::optional<double> spacing;
  std::int64_t seed = 1;  // signed, so that a negative seed is reported as such
  double t_final = 70.0;
  std::string linear_solver = "auto";
  bool full_log = false;
  bool summary_log = false;
  std::string vessel_subsystem = "diagrams/paper/subsystems/vessel.json";
  std::string out;

  void add_to(CLI::App& app);
  generators::FormationSpec spec() const;  // throws DiagramError for bad values
};

}  // namespace flotilla::cli
