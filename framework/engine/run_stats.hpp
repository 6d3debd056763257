#pragma once
// What a run did, for run.json and benchmarks.
#include <string>

namespace flotilla {

struct RunStats {
  long steps = 0;
  long rhs_evaluations = 0;         // right-hand-side calls by the integrator
  std::string linear_solver;        // the one used ("dense", "klu", "krylov", "none"; "" for rk4)
  long jacobian_evaluations = 0;    // dense and klu: difference-quotient Jacobians
  long jacobian_nonzeros = 0;       // klu: entries of the sparsity pattern
  long jacobian_column_groups = 0;  // klu: right-hand sides per Jacobian
  long symbolic_analyses = 0;       // klu: orderings of the pattern (AMD), one per run
  long linear_setups = 0;
  long linear_iterations = 0;         // Krylov: GMRES iterations
  long jacobian_vector_products = 0;  // Krylov: Jv products
  long linear_rhs_evaluations = 0;    // RHS calls made for Jacobians or Jv
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long error_test_failures = 0;
  long discrete_hits = 0;  // event times at which discrete blocks ran
  long events = 0;         // state events: rows of events.csv (one per block and event time)
  long time_events = 0;    // time events (Step, Pulse, Ramp switching), one per block and time
  long reinitializations = 0;
  long output_rows = 0;
  double wall_seconds = 0.0;
};

}  // namespace flotilla
