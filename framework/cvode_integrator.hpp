#pragma once
#include <string>

#include "framework/integrator.hpp"

struct _generic_N_Vector;
struct _generic_SUNLinearSolver;
struct _generic_SUNMatrix;
struct _generic_SUNNonlinearSolver;
struct _SUNContext;

namespace flotilla {

// SUNDIALS CVODE (6.4): BDF or Adams with the linear solver of the settings.
class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(const SolverSettings& settings, OdeSystem& system, int size);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t, std::span<const double> x) override;
  void advance(double tout, double tstop, std::span<double> x) override;
  void collect(RunStats& stats) const override;

  // Called by CVODE's error handler.
  void record_error(const char* function, const char* message);

 private:
  void check(int flag, const char* call) const;
  void add_counters(RunStats& stats) const;

  SolverSettings settings_;
  OdeSystem& system_;
  int size_;
  bool krylov_ = false;
  bool newton_ = false;
  bool initialized_ = false;
  _SUNContext* context_ = nullptr;
  _generic_N_Vector* y_ = nullptr;
  _generic_SUNMatrix* matrix_ = nullptr;
  _generic_SUNLinearSolver* linear_solver_ = nullptr;
  _generic_SUNNonlinearSolver* nonlinear_solver_ = nullptr;
  void* memory_ = nullptr;
  RunStats before_reset_;  // counters of the segments before the last CVodeReInit
  std::string last_error_;
};

}  // namespace flotilla
