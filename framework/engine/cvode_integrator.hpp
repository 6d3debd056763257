#pragma once
// SUNDIALS CVODE (BDF or Adams) behind the Integrator interface, with the dense, sparse
// (KLU, the Jacobian filled by grouped differences) or matrix-free GMRES linear solver.
#include <string>
#include <vector>

#include "framework/engine/integrator.hpp"
#include "framework/engine/sundials_handles.hpp"

namespace flotilla {

// SUNDIALS CVODE (6.4): BDF or Adams with the linear solver of the settings.
class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(const SolverSettings& settings, OdeSystem& system, int size);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t, std::span<const double> x) override;
  Reached advance(double tout, double tstop, std::span<double> x) override;
  std::span<const int> zero_crossings_found() const override { return roots_found_; }
  void collect(RunStats& stats) const override;
  bool start_afresh() override;

  // Called by CVODE's error handler.
  void record_error(const char* function, const char* message);
  // Called by CVODE: the right-hand side, and the sparse Jacobian by grouped differences.
  int rhs(double t, const double* x, double* xdot) { return system_.rhs(t, x, xdot); }
  int roots(double t, const double* x, double* g) { return system_.zero_crossings(t, x, g); }
  int sparse_jacobian(double t, _generic_N_Vector* y, _generic_N_Vector* fy,
                      _generic_SUNMatrix* jacobian, _generic_N_Vector* y_perturbed,
                      _generic_N_Vector* f_perturbed);

 private:
  void check(int flag, const char* call) const;
  void add_counters(RunStats& stats) const;
  void attach_linear_solver();
  void set_tolerances_and_constraints();
  void set_direct_solver_frequencies();
  void init_root_finding();
  void step_to(double tout, double tstop);
  void hand_out(_generic_N_Vector* from, std::span<double> x) const;
  [[noreturn]] void fail(const std::string& reason, int flag);

  SolverSettings settings_;
  OdeSystem& system_;
  int size_;
  LinearSolver linear_solver_kind_ = LinearSolver::kNone;
  bool initialized_ = false;
  bool advanced_since_reset_ = false;  // CVode ran since the last (re)initialisation
  double t_reached_ = 0.0;             // where CVODE's last step ended
  double min_step_ = 0.0;              // the minimum step of the current advance()
  // A zero crossing CVODE located beyond the tout of the advance() that found it (y_ holds
  // the state there): handed out by the next advance() whose tout reaches it.
  bool root_pending_ = false;
  double root_time_ = 0.0;
  // The end of a step not yet handed out, for a system that observes steps (y_ holds the
  // state there): handed out once every tout before it has been.
  bool step_pending_ = false;
  long steps_since_output_ = 0;       // CVODE steps since advance() last reached a tout
  std::vector<int> root_directions_;  // per surface, CVODE's convention
  std::vector<int> roots_found_;      // per surface, of the last crossing located
  // Declared in the order they are made: freed in reverse, CVODE's memory first.
  SundialsHandle<_SUNContext> context_;
  SundialsHandle<_generic_N_Vector> y_;
  SundialsHandle<_generic_N_Vector> error_weights_;
  SundialsHandle<_generic_N_Vector> output_;  // the state interpolated at an output time
  SundialsHandle<_generic_SUNMatrix> matrix_;
  SundialsHandle<_generic_SUNLinearSolver> linear_solver_;
  SundialsHandle<_generic_SUNNonlinearSolver> nonlinear_solver_;
  CvodeMemory memory_;
  // The sparse solver's pattern and column groups, and its work space (allocated once).
  const SparsityPattern* pattern_ = nullptr;
  ColumnGroups groups_;
  std::vector<double> increments_;
  long sparse_jacobian_rhs_ = 0;  // right-hand sides spent on sparse Jacobians (all segments)
  RunStats before_reset_;         // counters of the segments before the last CVodeReInit
  std::string last_error_;
};

}  // namespace flotilla
