#pragma once
// Solver settings given on top of a diagram's own: by the command line (--rtol, ...) or
// by a sweep file's "solver" section. Each value that is set replaces the diagram's.
#include <optional>
#include <string>

#include "framework/engine/solver_settings.hpp"

namespace flotilla {

struct SolverOverrides {
  std::optional<std::string> method;         // "bdf", "adams", "rk4"
  std::optional<std::string> linear_solver;  // "auto", "dense", "klu", "krylov", "none"
  std::optional<double> rtol, atol, t_final, output_interval, max_step, rk4_step;

  // Writes the values that are set into `settings`; throws DiagramError for an unknown
  // method or linear solver. The caller validates the result (validate()), naming where
  // the values came from.
  void apply_to(SolverSettings& settings) const;
};

}  // namespace flotilla
