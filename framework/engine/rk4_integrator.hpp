#pragma once
#include <vector>

#include "framework/engine/integrator.hpp"

namespace flotilla {

// Classical fourth-order Runge-Kutta with a fixed step h. An interval [t, tout]
// is covered in n = ceil((tout - t) / h) equal steps (n = (tout - t) / h exactly
// when h divides the interval), so outputs and discrete hits are landed on exactly.
// It locates no zero crossings: the Simulator refuses rk4 for a diagram that has some.
class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(double step, OdeSystem& system, int size);
  void reset(double t, std::span<const double> x) override;
  Reached advance(double tout, double tstop, std::span<double> x) override;
  void collect(RunStats& stats) const override;

 private:
  void call(double t, const double* x, double* xdot);

  double step_;
  OdeSystem& system_;
  double t_ = 0.0;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  long steps_ = 0;
  long evaluations_ = 0;
};

}  // namespace flotilla
