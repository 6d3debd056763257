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

int cvode_sparse_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                          N_Vector tmp1, N_Vector tmp2, N_Vector /*tmp3*/) {
  return static_cast<CvodeIntegrator*>(user_data)->sparse_jacobian(t, y, fy, jacobian, tmp1, tmp2);
}

void cvode_error_handler(int /*code*/, const char* /*module*/, const char* function, char* msg,
                         void* data) {
  static_cast<CvodeIntegrator*>(data)->record_error(function, msg);
}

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
    check(CVodeSStolerances(memory_.get(), settings_.relative_tolerance,
                            settings_.absolute_tolerance),
          "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(memory_.get(), settings_.max_steps), "CVodeSetMaxNumSteps");
    if (settings_.max_step > 0.0)
      check(CVodeSetMaxStep(memory_.get(), settings_.max_step), "CVodeSetMaxStep");
    attach_linear_solver();
    initialized_ = true;
  } else {
    // The linear solver's counters restart at the first CVode call after a re-init, not
    // at the re-init: a segment in which CVode never ran still shows the previous one's.
    if (advanced_since_reset_) add_counters(before_reset_);
    check(CVodeReInit(memory_.get(), t, y_.get()), "CVodeReInit");
  }
  advanced_since_reset_ = false;
  if (settings_.initial_step > 0.0)
    check(CVodeSetInitStep(memory_.get(), settings_.initial_step), "CVodeSetInitStep");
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
      return;
    case LinearSolver::kSparse:
      matrix_.reset(SUNSparseMatrix(size_, size_, pattern_->nonzeros(), CSC_MAT, context_.get()));
      if (matrix_ == nullptr) throw Error("cvode: cannot allocate the sparse Jacobian");
      linear_solver_.reset(SUNLinSol_KLU(y_.get(), matrix_.get(), context_.get()));
      if (linear_solver_ == nullptr) throw Error("cvode: cannot create the KLU solver");
      // AMD on A + A^T (KLU's own default; SUNDIALS' is COLAMD): the vessel's Jacobian is
      // an arrow (many weights, each coupled to a few velocities), which AMD factors with
      // little fill; COLAMD gives 6x the fill and 15x the refactorisation time here.
      check(SUNLinSol_KLUSetOrdering(linear_solver_.get(), 0), "SUNLinSol_KLUSetOrdering");
      check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()),
            "CVodeSetLinearSolver");
      check(CVodeSetJacFn(memory_.get(), cvode_sparse_jacobian), "CVodeSetJacFn");
      return;
    case LinearSolver::kNone:
    case LinearSolver::kAutomatic:
      nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, context_.get()));
      check(CVodeSetNonlinearSolver(memory_.get(), nonlinear_solver_.get()),
            "CVodeSetNonlinearSolver");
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

void CvodeIntegrator::advance(double tout, double tstop, std::span<double> x) {
  check(CVodeSetStopTime(memory_.get(), tstop), "CVodeSetStopTime");
  realtype reached = 0.0;
  last_error_.clear();
  advanced_since_reset_ = true;
  const int flag = CVode(memory_.get(), tout, y_.get(), &reached, CV_NORMAL);
  if (flag < 0) {
    realtype t_current = reached;
    CVodeGetCurrentTime(memory_.get(), &t_current);
    std::ostringstream msg;
    msg.precision(10);
    msg << "solver failed at t = " << t_current << ": " << flag_name(flag);
    if (!last_error_.empty()) msg << " (" << last_error_ << ")";
    throw SolverError(msg.str(), t_current);
  }
  const double* y = N_VGetArrayPointer(y_.get());
  std::copy(y, y + size_, x.begin());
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
  }
}

}  // namespace flotilla
