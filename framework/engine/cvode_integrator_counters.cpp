// CvodeIntegrator's counters (CVODE's and its linear solver's, added up across the
// re-initialisations of a run) and the start of a new run on what it holds.
#include <cvode/cvode.h>

#include "framework/engine/cvode_integrator.hpp"
#include "framework/engine/klu_kept_analysis.hpp"

namespace flotilla {

// The next reset() re-initialises CVODE (CVodeReInit: its counters and step history start
// again, as after CVodeInit) on the memory, linear solver and settings it has; what this
// object adds up across re-initialisations starts again too.
bool CvodeIntegrator::start_afresh() {
  before_reset_ = RunStats{};
  sparse_jacobian_rhs_ = 0;
  advanced_since_reset_ = false;
  steps_since_output_ = 0;
  if (linear_solver_kind_ == LinearSolver::kSparse) klu_start_afresh(linear_solver_.get());
  return true;
}

void CvodeIntegrator::add_counters(RunStats& s) const {
  long v = 0;
  if (CVodeGetNumSteps(memory_.get(), &v) == CV_SUCCESS) s.steps += v;
  if (CVodeGetNumRhsEvals(memory_.get(), &v) == CV_SUCCESS) s.rhs_evaluations += v;
  if (CVodeGetNumErrTestFails(memory_.get(), &v) == CV_SUCCESS) s.error_test_failures += v;
  if (CVodeGetNumNonlinSolvIters(memory_.get(), &v) == CV_SUCCESS) s.nonlinear_iterations += v;
  if (CVodeGetNumNonlinSolvConvFails(memory_.get(), &v) == CV_SUCCESS)
    s.nonlinear_convergence_failures += v;
  if (linear_solver_kind_ != LinearSolver::kNone) {
    if (CVodeGetNumLinSolvSetups(memory_.get(), &v) == CV_SUCCESS) s.linear_setups += v;
    if (CVodeGetNumLinRhsEvals(memory_.get(), &v) == CV_SUCCESS) s.linear_rhs_evaluations += v;
    if (linear_solver_kind_ == LinearSolver::kKrylov) {
      if (CVodeGetNumLinIters(memory_.get(), &v) == CV_SUCCESS) s.linear_iterations += v;
      if (CVodeGetNumJtimesEvals(memory_.get(), &v) == CV_SUCCESS) s.jacobian_vector_products += v;
    } else if (CVodeGetNumJacEvals(memory_.get(), &v) == CV_SUCCESS) {
      s.jacobian_evaluations += v;
    }
  }
}

void CvodeIntegrator::collect(RunStats& stats) const {
  auto add = [](RunStats& into, const RunStats& from) {
    into.steps += from.steps;
    into.rhs_evaluations += from.rhs_evaluations;
    into.error_test_failures += from.error_test_failures;
    into.nonlinear_iterations += from.nonlinear_iterations;
    into.nonlinear_convergence_failures += from.nonlinear_convergence_failures;
    into.linear_setups += from.linear_setups;
    into.linear_rhs_evaluations += from.linear_rhs_evaluations;
    into.linear_iterations += from.linear_iterations;
    into.jacobian_vector_products += from.jacobian_vector_products;
    into.jacobian_evaluations += from.jacobian_evaluations;
  };
  add(stats, before_reset_);
  if (advanced_since_reset_) add_counters(stats);
  stats.linear_rhs_evaluations += sparse_jacobian_rhs_;
  stats.linear_solver = to_string(linear_solver_kind_);
  if (linear_solver_kind_ == LinearSolver::kSparse) {
    stats.jacobian_nonzeros = pattern_->nonzeros();
    stats.jacobian_column_groups = groups_.count;
    stats.symbolic_analyses = klu_symbolic_analyses(linear_solver_.get());
  }
}

}  // namespace flotilla
