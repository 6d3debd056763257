#include "framework/engine/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "framework/engine/error.hpp"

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

int cvode_sparse_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                          N_Vector tmp1, N_Vector tmp2, N_Vector /*tmp3*/) {
  return static_cast<CvodeIntegrator*>(user_data)->sparse_jacobian(t, y, fy, jacobian, tmp1, tmp2);
}

// Up to this many states, auto takes the dense solver: its n right-hand sides and O(n^3)
// factorisation per Jacobian cost less there than the bookkeeping of a sparse one.
constexpr int kDenseAutomaticLimit = 64;
// Above this many, auto takes matrix-free GMRES: KLU's factors and the Jacobian outgrow
// the caches and its cost per state rises (measured on the formation: KLU is 20 % faster
// than GMRES at 50 vessels, 5150 states, and 20 % slower at 1000 vessels, 103000 states;
// GMRES' cost per state stays flat). See README, Performance.
constexpr int kSparseAutomaticLimit = 40000;

void cvode_error_handler(int /*code*/, const char* /*module*/, const char* function, char* msg,
                         void* data) {
  static_cast<CvodeIntegrator*>(data)->record_error(function, msg);
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(const SolverSettings& settings, OdeSystem& system, int size)
    : settings_(settings), system_(system), size_(size) {
  if (SUNContext_Create(nullptr, &context_) != 0) throw Error("cvode: cannot create a context");
  y_ = N_VNew_Serial(size, context_);
  if (y_ == nullptr) throw Error("cvode: cannot allocate the state vector");
  N_VConst(0.0, y_);
  memory_ = CVodeCreate(settings.method == Method::kAdams ? CV_ADAMS : CV_BDF, context_);
  if (memory_ == nullptr) throw Error("cvode: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(memory_, cvode_error_handler, this), "CVodeSetErrHandlerFn");

  const bool wants_pattern =
      settings.linear_solver == LinearSolver::kSparse ||
      (settings.linear_solver == LinearSolver::kAutomatic && settings.method == Method::kBdf &&
       size > kDenseAutomaticLimit && size <= kSparseAutomaticLimit);
  if (wants_pattern) pattern_ = system.jacobian_pattern();
  linear_solver_kind_ = resolve_linear_solver(settings, size, pattern_);
  if (linear_solver_kind_ == LinearSolver::kSparse) {
    if (pattern_ == nullptr || pattern_->size != size)
      throw Error(
          "the klu linear solver needs the Jacobian's sparsity pattern, which this "
          "system does not give");
    groups_ = group_columns(*pattern_);
    increments_.assign(static_cast<std::size_t>(size), 0.0);
    error_weights_ = N_VClone(y_);
    if (error_weights_ == nullptr) throw Error("cvode: cannot allocate the error weights");
  }
}

LinearSolver resolve_linear_solver(const SolverSettings& settings, int size,
                                   const SparsityPattern* pattern) {
  if (settings.linear_solver != LinearSolver::kAutomatic) return settings.linear_solver;
  if (settings.method != Method::kBdf) return LinearSolver::kNone;
  if (size > kSparseAutomaticLimit) return LinearSolver::kKrylov;
  if (size <= kDenseAutomaticLimit || pattern == nullptr) return LinearSolver::kDense;
  return LinearSolver::kSparse;
}

CvodeIntegrator::~CvodeIntegrator() {
  if (memory_ != nullptr) CVodeFree(&memory_);
  if (linear_solver_ != nullptr) SUNLinSolFree(linear_solver_);
  if (nonlinear_solver_ != nullptr) SUNNonlinSolFree(nonlinear_solver_);
  if (matrix_ != nullptr) SUNMatDestroy(matrix_);
  if (error_weights_ != nullptr) N_VDestroy(error_weights_);
  if (y_ != nullptr) N_VDestroy(y_);
  if (context_ != nullptr) SUNContext_Free(&context_);
}

void CvodeIntegrator::record_error(const char* function, const char* message) {
  last_error_ = std::string(function) + ": " + message;
}

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag < 0)
    throw Error(std::string("cvode: ") + call + " failed (" + flag_name(flag) + ")" +
                (last_error_.empty() ? "" : ": " + last_error_));
}

void CvodeIntegrator::reset(double t, std::span<const double> x) {
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(y_));
  if (!initialized_) {
    check(CVodeInit(memory_, cvode_rhs, t, y_), "CVodeInit");
    check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
    check(CVodeSStolerances(memory_, settings_.relative_tolerance, settings_.absolute_tolerance),
          "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(memory_, settings_.max_steps), "CVodeSetMaxNumSteps");
    if (settings_.max_step > 0.0)
      check(CVodeSetMaxStep(memory_, settings_.max_step), "CVodeSetMaxStep");
    attach_linear_solver();
    initialized_ = true;
  } else {
    // The linear solver's counters restart at the first CVode call after a re-init, not
    // at the re-init: a segment in which CVode never ran still shows the previous one's.
    if (advanced_since_reset_) add_counters(before_reset_);
    check(CVodeReInit(memory_, t, y_), "CVodeReInit");
  }
  advanced_since_reset_ = false;
  if (settings_.initial_step > 0.0)
    check(CVodeSetInitStep(memory_, settings_.initial_step), "CVodeSetInitStep");
}

void CvodeIntegrator::attach_linear_solver() {
  switch (linear_solver_kind_) {
    case LinearSolver::kKrylov:
      linear_solver_ = SUNLinSol_SPGMR(y_, SUN_PREC_NONE, 0, context_);
      check(CVodeSetLinearSolver(memory_, linear_solver_, nullptr), "CVodeSetLinearSolver");
      return;
    case LinearSolver::kDense:
      matrix_ = SUNDenseMatrix(size_, size_, context_);
      linear_solver_ = SUNLinSol_Dense(y_, matrix_, context_);
      check(CVodeSetLinearSolver(memory_, linear_solver_, matrix_), "CVodeSetLinearSolver");
      return;
    case LinearSolver::kSparse:
      matrix_ = SUNSparseMatrix(size_, size_, pattern_->nonzeros(), CSC_MAT, context_);
      if (matrix_ == nullptr) throw Error("cvode: cannot allocate the sparse Jacobian");
      linear_solver_ = SUNLinSol_KLU(y_, matrix_, context_);
      if (linear_solver_ == nullptr) throw Error("cvode: cannot create the KLU solver");
      // AMD on A + A^T (KLU's own default; SUNDIALS' is COLAMD): the vessel's Jacobian is
      // an arrow (many weights, each coupled to a few velocities), which AMD factors with
      // little fill; COLAMD gives 6x the fill and 15x the refactorisation time here.
      check(SUNLinSol_KLUSetOrdering(linear_solver_, 0), "SUNLinSol_KLUSetOrdering");
      check(CVodeSetLinearSolver(memory_, linear_solver_, matrix_), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(memory_, cvode_sparse_jacobian), "CVodeSetJacFn");
      return;
    case LinearSolver::kNone:
    case LinearSolver::kAutomatic:
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      check(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "CVodeSetNonlinearSolver");
      return;
  }
}

// J = d f / d y by differences, one right-hand side per group of columns that share no
// row; the increments are those of CVODE's own dense difference quotient (cvLsDenseDQJac):
// inc_j = max(sqrt(eps) |y_j|, min_inc / w_j), min_inc from the weighted norm of f.
int CvodeIntegrator::sparse_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                                     N_Vector y_perturbed, N_Vector f_perturbed) {
  constexpr double kMinIncrementMultiplier = 1000.0;
  const double unit_roundoff = std::numeric_limits<double>::epsilon();
  const double sqrt_roundoff = std::sqrt(unit_roundoff);
  check(CVodeGetErrWeights(memory_, error_weights_), "CVodeGetErrWeights");
  realtype h = 0.0;
  check(CVodeGetCurrentStep(memory_, &h), "CVodeGetCurrentStep");
  const double f_norm = N_VWrmsNorm(fy, error_weights_);
  const double min_increment =
      f_norm != 0.0 ? kMinIncrementMultiplier * std::fabs(h) * unit_roundoff * size_ * f_norm : 1.0;

  const double* y0 = N_VGetArrayPointer(y);
  const double* f0 = N_VGetArrayPointer(fy);
  const double* w = N_VGetArrayPointer(error_weights_);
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

void CvodeIntegrator::advance(double tout, double tstop, std::span<double> x) {
  check(CVodeSetStopTime(memory_, tstop), "CVodeSetStopTime");
  realtype reached = 0.0;
  last_error_.clear();
  advanced_since_reset_ = true;
  const int flag = CVode(memory_, tout, y_, &reached, CV_NORMAL);
  if (flag < 0) {
    realtype t_current = reached;
    CVodeGetCurrentTime(memory_, &t_current);
    std::ostringstream msg;
    msg.precision(10);
    msg << "solver failed at t = " << t_current << ": " << flag_name(flag);
    if (!last_error_.empty()) msg << " (" << last_error_ << ")";
    throw SolverError(msg.str(), t_current);
  }
  const double* y = N_VGetArrayPointer(y_);
  std::copy(y, y + size_, x.begin());
}

void CvodeIntegrator::add_counters(RunStats& s) const {
  long v = 0;
  if (CVodeGetNumSteps(memory_, &v) == CV_SUCCESS) s.steps += v;
  if (CVodeGetNumRhsEvals(memory_, &v) == CV_SUCCESS) s.rhs_evaluations += v;
  if (CVodeGetNumErrTestFails(memory_, &v) == CV_SUCCESS) s.error_test_failures += v;
  if (CVodeGetNumNonlinSolvIters(memory_, &v) == CV_SUCCESS) s.nonlinear_iterations += v;
  if (CVodeGetNumNonlinSolvConvFails(memory_, &v) == CV_SUCCESS)
    s.nonlinear_convergence_failures += v;
  if (linear_solver_kind_ != LinearSolver::kNone) {
    if (CVodeGetNumLinSolvSetups(memory_, &v) == CV_SUCCESS) s.linear_setups += v;
    if (CVodeGetNumLinRhsEvals(memory_, &v) == CV_SUCCESS) s.linear_rhs_evaluations += v;
    if (linear_solver_kind_ == LinearSolver::kKrylov) {
      if (CVodeGetNumLinIters(memory_, &v) == CV_SUCCESS) s.linear_iterations += v;
      if (CVodeGetNumJtimesEvals(memory_, &v) == CV_SUCCESS) s.jacobian_vector_products += v;
    } else if (CVodeGetNumJacEvals(memory_, &v) == CV_SUCCESS) {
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
  }
}

// Integrates a diagram without continuous states: only time advances.
class NoStateIntegrator final : public Integrator {
 public:
  void reset(double, std::span<const double>) override {}
  void advance(double, double, std::span<double>) override {}
  void collect(RunStats&) const override {}
};

}  // namespace flotilla

#include "framework/engine/rk4_integrator.hpp"

namespace flotilla {

std::unique_ptr<Integrator> make_integrator(const SolverSettings& settings, OdeSystem& system,
                                            int size) {
  if (size == 0) return std::make_unique<NoStateIntegrator>();
  if (settings.method == Method::kRk4)
    return std::make_unique<Rk4Integrator>(settings.rk4_step, system, size);
  return std::make_unique<CvodeIntegrator>(settings, system, size);
}

}  // namespace flotilla
