#pragma once
// The integrators the Simulator drives: CVODE (BDF or Adams) and fixed-step RK4.
#include <memory>
#include <span>

#include "framework/engine/run_stats.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/engine/sparsity_pattern.hpp"

namespace flotilla {

// The ODE x_dot = f(t, x). rhs returns 0 on success and 1 when xdot is not finite
// (a recoverable failure: the integrator may retry with a smaller step).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int rhs(double t, const double* x, double* xdot) = 0;
  // The sparsity pattern of d(xdot)/dx, for the sparse direct solver; nullptr when the
  // system cannot say (the sparse solver then refuses to start).
  virtual const SparsityPattern* jacobian_pattern() { return nullptr; }
  // Per-state absolute tolerances (one per state), or empty when every state takes the
  // solver's atol.
  virtual std::span<const double> absolute_tolerances() const { return {}; }
  // Per-state inequality constraints in CVODE's convention (0: none, 1: x >= 0), or
  // empty when there are none.
  virtual std::span<const double> state_constraints() const { return {}; }
  // The zero-crossing surfaces for the integrator's root finding, one direction each in
  // CVODE's convention (1: rising only, -1: falling only, 0: either); empty when none.
  virtual std::span<const int> zero_crossing_directions() const { return {}; }
  // The surfaces' values g(t, x) (one per direction); returns 0 (CVODE's convention).
  virtual int zero_crossings(double /*t*/, const double* /*x*/, double* /*g*/) { return 0; }
  // True when the system wants to see the end of every integrator step (its major steps:
  // blocks with memory or watched surfaces): advance() then also stops at each step's end.
  virtual bool observes_steps() const { return false; }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // (Re)starts the integration at (t, x): at the start and after each discrete hit.
  virtual void reset(double t, std::span<const double> x) = 0;
  // Where advance() stopped: at tout, or earlier at a located zero crossing or (for a
  // system that observes steps) at the end of a step; a step may also end at tout.
  struct Reached {
    double time = 0.0;
    bool at_zero_crossing = false;
    bool at_step_end = false;
  };
  // Integrates to tout, never stepping past tstop (>= tout), and writes x(tout); or, when
  // a zero crossing of the system lies in (t, tout], stops at the first one and writes
  // x there (zero_crossings_found() tells which); or, when the system observes steps,
  // stops at the end of the first step that ends before tout. Throws SolverError with the
  // time and the solver's reason on failure.
  virtual Reached advance(double tout, double tstop, std::span<double> x) = 0;
  // After advance() stopped at a zero crossing: per surface 1 (rising through zero), -1
  // (falling) or 0 (no crossing).
  virtual std::span<const int> zero_crossings_found() const { return {}; }
  // Adds this integrator's counters since it was made or started afresh (over all its
  // resets) to stats.
  virtual void collect(RunStats& stats) const = 0;
  // Prepares a new run on what this integrator holds, whose numbers are then a new
  // integrator's: the counters start from zero, the next reset() starts as the first did.
  // Returns false if this integrator cannot (a new one is made then).
  virtual bool start_afresh() { return false; }
};

// The integrator the settings ask for (framework/engine/integrator_factory.cpp): none
// for a system without states, RK4, or CVODE with the linear solver of
// linear_solver_choice.hpp.
std::unique_ptr<Integrator> make_integrator(const SolverSettings& settings, OdeSystem& system,
                                            int size);

}  // namespace flotilla
