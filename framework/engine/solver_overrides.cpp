#include "framework/engine/solver_overrides.hpp"

namespace flotilla {

void SolverOverrides::apply_to(SolverSettings& s) const {
  if (method) s.method = parse_method(*method);
  if (linear_solver) s.linear_solver = parse_linear_solver(*linear_solver);
  if (rtol) s.relative_tolerance = *rtol;
  if (atol) s.absolute_tolerance = *atol;
  if (t_final) s.final_time = *t_final;
  if (output_interval) s.output_interval = *output_interval;
  if (max_step) s.max_step = *max_step;
  if (rk4_step) s.rk4_step = *rk4_step;
}

}  // namespace flotilla
