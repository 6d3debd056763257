#include "framework/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "framework/error.hpp"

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
  auto* system = static_cast<OdeSystem*>(user_data);
  return system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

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

  LinearSolver ls = settings.linear_solver;
  if (ls == LinearSolver::kAutomatic)
    ls = settings.method == Method::kAdams ? LinearSolver::kNone : LinearSolver::kDense;
  newton_ = ls != LinearSolver::kNone;
  krylov_ = ls == LinearSolver::kKrylov;
}

CvodeIntegrator::~CvodeIntegrator() {
  if (memory_ != nullptr) CVodeFree(&memory_);
  if (linear_solver_ != nullptr) SUNLinSolFree(linear_solver_);
  if (nonlinear_solver_ != nullptr) SUNNonlinSolFree(nonlinear_solver_);
  if (matrix_ != nullptr) SUNMatDestroy(matrix_);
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
    check(CVodeSetUserData(memory_, &system_), "CVodeSetUserData");
    check(CVodeSStolerances(memory_, settings_.relative_tolerance, settings_.absolute_tolerance),
          "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(memory_, settings_.max_steps), "CVodeSetMaxNumSteps");
    if (settings_.max_step > 0.0)
      check(CVodeSetMaxStep(memory_, settings_.max_step), "CVodeSetMaxStep");
    if (newton_) {
      if (krylov_) {
        linear_solver_ = SUNLinSol_SPGMR(y_, SUN_PREC_NONE, 0, context_);
        check(CVodeSetLinearSolver(memory_, linear_solver_, nullptr), "CVodeSetLinearSolver");
      } else {
        matrix_ = SUNDenseMatrix(size_, size_, context_);
        linear_solver_ = SUNLinSol_Dense(y_, matrix_, context_);
        check(CVodeSetLinearSolver(memory_, linear_solver_, matrix_), "CVodeSetLinearSolver");
      }
    } else {
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      check(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "CVodeSetNonlinearSolver");
    }
    initialized_ = true;
  } else {
    add_counters(before_reset_);
    check(CVodeReInit(memory_, t, y_), "CVodeReInit");
  }
  if (settings_.initial_step > 0.0)
    check(CVodeSetInitStep(memory_, settings_.initial_step), "CVodeSetInitStep");
}

void CvodeIntegrator::advance(double tout, double tstop, std::span<double> x) {
  check(CVodeSetStopTime(memory_, tstop), "CVodeSetStopTime");
  realtype reached = 0.0;
  last_error_.clear();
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
  if (newton_) {
    if (CVodeGetNumLinSolvSetups(memory_, &v) == CV_SUCCESS) s.linear_setups += v;
    if (CVodeGetNumLinRhsEvals(memory_, &v) == CV_SUCCESS) s.linear_rhs_evaluations += v;
    if (krylov_) {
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
  if (initialized_) add_counters(stats);
}

// Integrates a diagram without continuous states: only time advances.
class NoStateIntegrator final : public Integrator {
 public:
  void reset(double, std::span<const double>) override {}
  void advance(double, double, std::span<double>) override {}
  void collect(RunStats&) const override {}
};

}  // namespace flotilla

#include "framework/rk4_integrator.hpp"

namespace flotilla {

std::unique_ptr<Integrator> make_integrator(const SolverSettings& settings, OdeSystem& system,
                                            int size) {
  if (size == 0) return std::make_unique<NoStateIntegrator>();
  if (settings.method == Method::kRk4)
    return std::make_unique<Rk4Integrator>(settings.rk4_step, system, size);
  return std::make_unique<CvodeIntegrator>(settings, system, size);
}

}  // namespace flotilla
