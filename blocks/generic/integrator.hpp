#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// What an Integrator may add to x_dot = u: an external reset and output limits.
struct IntegratorOptions {
  // The direction of the reset input's crossing of zero that resets x to the value input
  // (Simulink's External reset); none: no reset, value or reset inputs.
  std::optional<CrossingDirection> reset;
  // Limits on x (Simulink's "Limit output"), one per element, -/+infinity for none;
  // empty: none at all.
  Eigen::VectorXd lower_limit;
  Eigen::VectorXd upper_limit;
};

// x_dot = u, y = x, x(0) = initial_condition. Optionally reset to the input `value` when
// the input `reset` crosses zero, and held at its limits (anti-windup): element i stops
// at a limit it reaches (mode +1 upper, -1 lower, 0 free) and stays there, x_dot_i = 0
// and y_i the limit, until u_i points back inside.
class Integrator final : public Block {
 public:
  explicit Integrator(Eigen::VectorXd initial_condition);
  Integrator(Eigen::VectorXd initial_condition, IntegratorOptions options);
  void outputs(const Context& ctx) const override;
  void derivatives(const Context& ctx, VectorMap xdot) const override;
  void initial_conditions(const Context& ctx, VectorMap x0, VectorMap xd0) const override;
  void zero_crossings(const Context& ctx, std::span<double> g) const override;
  void on_zero_crossing(const Context& ctx, EventContext& event) const override;
  void major_step(const Context& ctx, EventContext& event) const override;
  // y = x, xdot = u: the simulator copies them itself (Block::is_plain_integrator).
  bool is_plain_integrator() const override { return !limited_; }

 private:
  void declare_limits(std::vector<ZeroCrossingSurface>& surfaces);
  bool crossed(const EventContext& event, int surface) const {
    return surface >= 0 && event.crossed(surface);
  }
  // The mode of free element i at x (which it clamps to a limit it reached or passed).
  double hold(int i, double& x, double u, bool reached_upper, bool reached_lower) const;

  Eigen::VectorXd initial_condition_;  // clamped to the limits
  bool reset_ = false;
  bool limited_ = false;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  // Per element, the index of its surfaces (-1: none): x - upper, x - lower, and u while
  // held at a limit.
  std::vector<int> upper_surface_;
  std::vector<int> lower_surface_;
  std::vector<int> release_surface_;
};

}  // namespace flotilla::blocks
