#pragma once
// Options shared by the commands that load a diagram.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "framework/json_loader.hpp"
#include "framework/solver_settings.hpp"

namespace flotilla::cli {

struct DiagramOptions {
  std::string diagram;
  std::vector<std::string> variants;    // name=choice
  std::vector<std::string> parameters;  // name=value

  void add_to(CLI::App& app);
  LoadOptions load_options() const;  // throws DiagramError for a malformed k=v
};

struct SolverOverrides {
  std::optional<std::string> method;
  std::optional<std::string> linear_solver;
  std::optional<double> rtol, atol, t_final, output_interval, max_step, rk4_step;

  void add_to(CLI::App& app);
  void apply(SolverSettings& settings) const;  // throws DiagramError for bad values
};

}  // namespace flotilla::cli
