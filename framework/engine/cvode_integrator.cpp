#include "framework/engine/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/klu_kept_analysis.hpp"
#include "framework/engine/linear_solver_choice.hpp"

namespace flotilla {

namespace {

// CVodeGetReturnFlagName returns a malloc'ed string.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "unknown flag";
  std::free(name);
  return out;
}

int cvode_rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  return static_cast<CvodeIntegrator*>(user_data)->rhs(t, N_VGetArrayPointer(y),
                                                       N_VGetArrayPointer(ydot));
}

int cvode_roots(realtype t, N_Vector y, realtype* g, void* user_data) {
  return static_cast<CvodeIntegrator*>(user_data)->roots(t, N_VGetArrayPointer(y), g);
}

int cvode_sparse_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                          N_Vector tmp1, N_Vector tmp2, N_Vector /*tmp3*/) {
  return static_cast<CvodeIntegrator*>(user_data)->sparse_jacobian(t, y, fy, jacobian, tmp1, tmp2);
}

void cvode_error_handler(int /*code*/, const char* /*module*/, const char* function, char* msg,
                         void* data) {
  static_cast<CvodeIntegrator*>(data)->record_error(function, msg);
}

// The dense and sparse solvers set up Newton's matrix I - gamma J at least every
// kLinearSetupInterval steps (CVODE's default: 20), each time with a Jacobian evaluated
// anew (CVODE's default: only every 51 steps). CVODE carries Newton's convergence-rate
// estimate from step to step and resets it only at a setup: a small rate, estimated while
// the matrix was fresh, lets it accept a later step's first correction as converged when
// the matrix has gone stale. On the Oregonator at rtol = atol = 1e-4 the long steps of
// the slow phase (h = 9 at order 4) so let y1 drift off its slow manifold
// y1 = y2 / (y2 - 1) (1.17 instead of 1.41 at t = 284.5), and at the next spike the error
// test fails seven times at every step size (CV_ERR_FAILURE). Over 90 runs of the diagram
// (dense and klu, rtol = atol from 1e-3 to 1e-6, y1(0) perturbed by up to 1e-4) 22 fail
// with CVODE's defaults, 2 with setups every 2 steps, 5 with Jacobians every 5 steps, and
// none with both as here; the right-hand sides (Jacobians included) stay within a factor
// 2 on the stiff examples. Krylov has no matrix and keeps CVODE's defaults.
constexpr long kLinearSetupInterval = 10;
constexpr long kJacobianInterval = 1;  // a new Jacobian at every setup

}  // namespace

CvodeIntegrator::CvodeIntegrator(const SolverSettings& settings, OdeSystem& system, int size)
    : settings_(settings), system_(system), size_(size) {
  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0) throw Error("cvode: cannot create a context");
  context_.reset(context);
  y_.reset(N_VNew_Serial(size, context));
  if (y_ == nullptr) throw Error("cvode: cannot allocate the state vector");
  N_VConst(0.0, y_.get());
  memory_.reset(CVodeCreate(settings.method == Method::kAdams ? CV_ADAMS : CV_BDF, context));
  if (memory_ == nullptr) throw Error("cvode: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(memory_.get(), cvode_error_handler, this), "CVodeSetErrHandlerFn");

  if (wants_jacobian_pattern(settings, size)) pattern_ = system.jacobian_pattern();
  linear_solver_kind_ = resolve_linear_solver(settings, size, pattern_);
  if (linear_solver_kind_ == LinearSolver::kSparse) {
    if (pattern_ == nullptr || pattern_->size != size)
      throw Error(
          "the klu linear solver needs the Jacobian's sparsity pattern, which this "
          "system does not give");
    groups_ = group_columns(*pattern_);
    increments_.assign(static_cast<std::size_t>(size), 0.0);
    error_weights_.reset(N_VClone(y_.get()));
    if (error_weights_ == nullptr) throw Error("cvode: cannot allocate the error weights");
  }
  output_.reset(N_VClone(y_.get()));
  if (output_ == nullptr) throw Error("cvode: cannot allocate the output vector");
}

void SundialsDeleter::operator()(_SUNContext* context) const {
  SUNContext_Free(&context);
}
void SundialsDeleter::operator()(_generic_N_Vector* vector) const {
  N_VDestroy(vector);
}
void SundialsDeleter::operator()(_generic_SUNMatrix* matrix) const {
  SUNMatDestroy(matrix);
}
void SundialsDeleter::operator()(_generic_SUNLinearSolver* solver) const {
  SUNLinSolFree(solver);
}
void SundialsDeleter::operator()(_generic_SUNNonlinearSolver* solver) const {
  SUNNonlinSolFree(solver);
}
void CvodeMemoryDeleter::operator()(void* memory) const {
  CVodeFree(&memory);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::record_error(const char* function, const char* message) {
  last_error_ = std::string(function) + ": " + message;
}

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag < 0)
    throw Error(std::string("cvode: ") + call + " failed (" + flag_name(flag) + ")" +
                (last_error_.empty() ? "" : ": " + last_error_));
}

void CvodeIntegrator::reset(double t, std::span<const double> x) {
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(y_.get()));
  if (!initialized_) {
    check(CVodeInit(memory_.get(), cvode_rhs, t, y_.get()), "CVodeInit");
    check(CVodeSetUserData(memory_.get(), this), "CVodeSetUserData");
    set_tolerances_and_constraints();
    if (settings_.max_step > 0.0)
      check(CVodeSetMaxStep(memory_.get(), settings_.max_step), "CVodeSetMaxStep");
    attach_linear_solver();
    init_root_finding();
    initialized_ = true;
  } else {
    // The linear solver's counters restart at the first CVode call after a re-init, not
    // at the re-init: a segment in which CVode never ran still shows the previous one's.
    if (advanced_since_reset_) add_counters(before_reset_);
    check(CVodeReInit(memory_.get(), t, y_.get()), "CVodeReInit");
  }
  advanced_since_reset_ = false;
  root_pending_ = false;
  step_pending_ = false;
  t_reached_ = t;
  if (settings_.initial_step > 0.0)
    check(CVodeSetInitStep(memory_.get(), settings_.initial_step), "CVodeSetInitStep");
}

// The solver's rtol with one atol for all states, or the system's per-state atol; the
// system's non-negativity constraints (CVODE copies both vectors).
void CvodeIntegrator::set_tolerances_and_constraints() {
  const std::span<const double> atol = system_.absolute_tolerances();
  if (atol.empty()) {
    check(CVodeSStolerances(memory_.get(), settings_.relative_tolerance,
                            settings_.absolute_tolerance),
          "CVodeSStolerances");
  } else {
    SundialsHandle<_generic_N_Vector> tolerances(N_VClone(y_.get()));
    if (tolerances == nullptr) throw Error("cvode: cannot allocate the absolute tolerances");
    std::copy(atol.begin(), atol.end(), N_VGetArrayPointer(tolerances.get()));
    check(CVodeSVtolerances(memory_.get(), settings_.relative_tolerance, tolerances.get()),
          "CVodeSVtolerances");
  }
  const std::span<const double> constraints = system_.state_constraints();
  if (!constraints.empty()) {
    SundialsHandle<_generic_N_Vector> vector(N_VClone(y_.get()));
    if (vector == nullptr) throw Error("cvode: cannot allocate the constraints");
    std::copy(constraints.begin(), constraints.end(), N_VGetArrayPointer(vector.get()));
    check(CVodeSetConstraints(memory_.get(), vector.get()), "CVodeSetConstraints");
  }
}

void CvodeIntegrator::attach_linear_solver() {
  switch (linear_solver_kind_) {
    case LinearSolver::kKrylov:
      linear_solver_.reset(SUNLinSol_SPGMR(y_.get(), SUN_PREC_NONE, 0, context_.get()));
      check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), nullptr),
            "CVodeSetLinearSolver");
      return;
    case LinearSolver::kDense:
      matrix_.reset(SUNDenseMatrix(size_, size_, context_.get()));
      linear_solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), context_.get()));
      check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()),
            "CVodeSetLinearSolver");
      set_direct_solver_frequencies();
      return;
    case LinearSolver::kSparse:
      matrix_.reset(SUNSparseMatrix(size_, size_, pattern_->nonzeros(), CSC_MAT, context_.get()));
      if (matrix_ == nullptr) throw Error("cvode: cannot allocate the sparse Jacobian");
      // KLU with AMD, keeping its analysis of the (fixed) pattern across re-initialisations.
      linear_solver_.reset(make_klu_keeping_analysis(y_.get(), matrix_.get(), context_.get()));
      check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()),
            "CVodeSetLinearSolver");
      check(CVodeSetJacFn(memory_.get(), cvode_sparse_jacobian), "CVodeSetJacFn");
      set_direct_solver_frequencies();
      return;
    case LinearSolver::kNone:
    case LinearSolver::kAutomatic:
      nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, context_.get()));
      check(CVodeSetNonlinearSolver(memory_.get(), nonlinear_solver_.get()),
            "CVodeSetNonlinearSolver");
      return;
  }
}

void CvodeIntegrator::set_direct_solver_frequencies() {
  check(CVodeSetLSetupFrequency(memory_.get(), kLinearSetupInterval), "CVodeSetLSetupFrequency");
  check(CVodeSetJacEvalFrequency(memory_.get(), kJacobianInterval), "CVodeSetJacEvalFrequency");
}

// J = d f / d y by differences, one right-hand side per group of columns that share no
// row; the increments are those of CVODE's own dense difference quotient (cvLsDenseDQJac):
// inc_j = max(sqrt(eps) |y_j|, min_inc / w_j), min_inc from the weighted norm of f.
int CvodeIntegrator::sparse_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                                     N_Vector y_perturbed, N_Vector f_perturbed) {
  constexpr double kMinIncrementMultiplier = 1000.0;
  const double unit_roundoff = std::numeric_limits<double>::epsilon();
  const double sqrt_roundoff = std::sqrt(unit_roundoff);
  check(CVodeGetErrWeights(memory_.get(), error_weights_.get()), "CVodeGetErrWeights");
  realtype h = 0.0;
  check(CVodeGetCurrentStep(memory_.get(), &h), "CVodeGetCurrentStep");
  const double f_norm = N_VWrmsNorm(fy, error_weights_.get());
  const double min_increment =
      f_norm != 0.0 ? kMinIncrementMultiplier * std::fabs(h) * unit_roundoff * size_ * f_norm : 1.0;

  const double* y0 = N_VGetArrayPointer(y);
  const double* f0 = N_VGetArrayPointer(fy);
  const double* w = N_VGetArrayPointer(error_weights_.get());
  double* yp = N_VGetArrayPointer(y_perturbed);
  double* fp = N_VGetArrayPointer(f_perturbed);
  std::copy(y0, y0 + size_, yp);

  // The structure is written anew each time: CVODE zeroes the matrix (indices included).
  sunindextype* starts = SUNSparseMatrix_IndexPointers(jacobian);
  sunindextype* rows = SUNSparseMatrix_IndexValues(jacobian);
  double* values = SUNSparseMatrix_Data(jacobian);
  std::copy(pattern_->column_starts.begin(), pattern_->column_starts.end(), starts);
  std::copy(pattern_->rows.begin(), pattern_->rows.end(), rows);

  for (int g = 0; g < groups_.count; ++g) {
    const int first = groups_.group_starts[g];
    const int last = groups_.group_starts[g + 1];
    for (int k = first; k < last; ++k) {
      const int j = groups_.columns[k];
      const double increment = std::max(sqrt_roundoff * std::fabs(y0[j]), min_increment / w[j]);
      yp[j] = y0[j] + increment;
      increments_[j] = yp[j] - y0[j];  // the step actually taken, after rounding
    }
    const int flag = system_.rhs(t, yp, fp);
    ++sparse_jacobian_rhs_;
    if (flag != 0) return flag;
    for (int k = first; k < last; ++k) {
      const int j = groups_.columns[k];
      const double inverse = 1.0 / increments_[j];
      for (int e = pattern_->column_starts[j]; e < pattern_->column_starts[j + 1]; ++e)
        values[e] = (fp[pattern_->rows[e]] - f0[pattern_->rows[e]]) * inverse;
      yp[j] = y0[j];
    }
  }
  return 0;
}

// The system's zero-crossing surfaces, for CVODE's root finding (kept by CVodeReInit).
void CvodeIntegrator::init_root_finding() {
  const std::span<const int> directions = system_.zero_crossing_directions();
  if (directions.empty()) return;
  root_directions_.assign(directions.begin(), directions.end());
  roots_found_.assign(directions.size(), 0);
  const int count = static_cast<int>(directions.size());
  check(CVodeRootInit(memory_.get(), count, cvode_roots), "CVodeRootInit");
  check(CVodeSetRootDirection(memory_.get(), root_directions_.data()), "CVodeSetRootDirection");
  // A surface that is zero at a restart (a ball on the floor) is inactive until it leaves
  // zero: expected, not worth CVODE's warning.
  check(CVodeSetNoInactiveRootWarn(memory_.get()), "CVodeSetNoInactiveRootWarn");
}

// CVODE's own steps toward the stop time (the next sample hit or the end of the run), one
// per call, and the state at tout interpolated from the last one (CVodeGetDky): the steps
// depend on the diagram and its sample hits, never on the output grid. (CV_NORMAL towards
// each output time would estimate the first step from the first output time.) A step in
// which CVODE locates a zero crossing ends the advance at the crossing, if it is not
// beyond tout; else at tout, the crossing kept for the next advance.
Integrator::Reached CvodeIntegrator::advance(double tout, double tstop, std::span<double> x) {
  if (!root_pending_ && !step_pending_) step_to(tout, tstop);
  if (root_pending_ && root_time_ <= tout) {
    root_pending_ = false;
    steps_since_output_ = 0;
    hand_out(y_.get(), x);
    return {root_time_, true, false};
  }
  if (step_pending_ && t_reached_ < tout) {
    step_pending_ = false;
    hand_out(y_.get(), x);
    return {t_reached_, false, true};
  }
  const bool step_end = step_pending_ && t_reached_ == tout;
  if (step_end) step_pending_ = false;
  N_Vector at_tout = y_.get();
  if (tout != t_reached_) {
    check(CVodeGetDky(memory_.get(), tout, 0, output_.get()), "CVodeGetDky");
    at_tout = output_.get();
  }
  steps_since_output_ = 0;
  hand_out(at_tout, x);
  return {tout, false, step_end};
}

// CVODE's steps until one reaches tout (or tstop), or locates a zero crossing; for a
// system that observes steps, one step (its end then pending).
void CvodeIntegrator::step_to(double tout, double tstop) {
  check(CVodeSetStopTime(memory_.get(), tstop), "CVodeSetStopTime");
  min_step_ = minimum_step(settings_, std::max(std::fabs(t_reached_), std::fabs(tout)));
  check(CVodeSetMinStep(memory_.get(), min_step_), "CVodeSetMinStep");
  last_error_.clear();
  const bool one_step = system_.observes_steps();
  while (t_reached_ < tout) {
    if (steps_since_output_ == settings_.max_steps)
      fail("took max_steps = " + std::to_string(settings_.max_steps) +
               " steps without reaching the next output time " + format_number(tout),
           CV_TOO_MUCH_WORK);
    realtype reached = t_reached_;
    advanced_since_reset_ = true;
    const int flag = CVode(memory_.get(), tstop, y_.get(), &reached, CV_ONE_STEP);
    if (flag < 0) fail(last_error_, flag);
    ++steps_since_output_;
    if (flag == CV_ROOT_RETURN) {
      root_pending_ = true;
      root_time_ = reached;
      check(CVodeGetRootInfo(memory_.get(), roots_found_.data()), "CVodeGetRootInfo");
      realtype step_end = reached;
      check(CVodeGetCurrentTime(memory_.get(), &step_end), "CVodeGetCurrentTime");
      t_reached_ = step_end;
      return;
    }
    t_reached_ = reached;
    if (one_step) {
      step_pending_ = true;
      return;
    }
    if (flag == CV_TSTOP_RETURN) break;
  }
}

// Copies a state out of CVODE. CVODE accepts a step whose constraint violation is within
// the tolerance, and the interpolating polynomial may dip below a step's values: a
// non-negative state is handed out (to outputs, the log and a restart) clamped at 0.
void CvodeIntegrator::hand_out(N_Vector from, std::span<double> x) const {
  const double* y = N_VGetArrayPointer(from);
  std::copy(y, y + size_, x.begin());
  const std::span<const double> constraints = system_.state_constraints();
  for (std::size_t i = 0; i < constraints.size(); ++i)
    if (constraints[i] > 0.0 && x[i] < 0.0) x[i] = 0.0;
}

// Throws SolverError at CVODE's current time with the reason and what CVODE knew: the
// last state, the weighted local error estimates, the last step tried.
void CvodeIntegrator::fail(const std::string& reason, int flag) {
  realtype t_current = t_reached_;
  CVodeGetCurrentTime(memory_.get(), &t_current);
  FailedStep failed;
  const double* y = N_VGetArrayPointer(y_.get());
  failed.state.assign(y, y + size_);
  SundialsHandle<_generic_N_Vector> errors(N_VClone(y_.get()));
  SundialsHandle<_generic_N_Vector> weights(N_VClone(y_.get()));
  if (errors != nullptr && weights != nullptr &&
      CVodeGetEstLocalErrors(memory_.get(), errors.get()) == CV_SUCCESS &&
      CVodeGetErrWeights(memory_.get(), weights.get()) == CV_SUCCESS) {
    N_VProd(errors.get(), weights.get(), errors.get());
    const double* e = N_VGetArrayPointer(errors.get());
    failed.weighted_errors.assign(e, e + size_);
  }
  CVodeGetCurrentStep(memory_.get(), &failed.step);
  failed.step_too_small = (flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) &&
                          std::fabs(failed.step) <= min_step_ * (1.0 + 1e-9);
  failed.rhs_not_finite = flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR ||
                          flag == CV_RHSFUNC_FAIL || flag == CV_UNREC_RHSFUNC_ERR;
  std::ostringstream msg;
  msg.precision(10);
  msg << "solver failed at t = " << t_current << ": " << flag_name(flag);
  if (!reason.empty()) msg << " (" << reason << ")";
  if (failed.step_too_small) {
    char step[32];
    std::snprintf(step, sizeof step, "%.3g", min_step_);
    msg << "; the step fell to the minimum step " << step
        << (settings_.min_step > 0.0 ? " (solver.min_step)"
                                     : " (1000 units of roundoff of t, solver.min_step)");
  }
  throw SolverError(msg.str(), t_current, std::move(failed));
}

}  // namespace flotilla
