#include "blocks/marine/leader_trajectory.hpp"

#include <cmath>

#include "blocks/generic/param_helpers.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::blocks {

LeaderTrajectory::LeaderTrajectory(double radius, double rate) : radius_(radius), rate_(rate) {
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw DiagramError("radius must be a finite number >= 0, got " + detail::format_number(radius));
  if (!std::isfinite(rate))
    throw DiagramError("rate must be a finite number, got " + detail::format_number(rate));
  declare_output("eta0", 3, false);
  declare_output("eta0_dot", 3, false);
}

void LeaderTrajectory::outputs(const Context& ctx) const {
  // Section 4: eta0 = [R sin(w t), R - R cos(w t), w t] and its time derivative.
  const double phase = rate_ * ctx.time();
  const double s = std::sin(phase);
  const double c = std::cos(phase);
  VectorMap eta0 = ctx.output(kEta0);
  eta0[0] = radius_ * s;
  eta0[1] = radius_ - radius_ * c;
  eta0[2] = phase;
  VectorMap eta0_dot = ctx.output(kEta0Dot);
  eta0_dot[0] = radius_ * rate_ * c;
  eta0_dot[1] = radius_ * rate_ * s;
  eta0_dot[2] = rate_;
}

// clang-format off
FLOTILLA_REGISTER_BLOCK(leader_trajectory, {
  .name = "LeaderTrajectory",
  .category = "marine",
  .summary = "eta0 = [R sin(w t), R - R cos(w t), w t], the leader's circle, and its derivative",
  .params = {{"radius", "number", "4", "the radius R >= 0 of the circle [m]"},
             {"rate", "number", "0.1", "the angular rate w [rad/s] (negative: clockwise)"}},
  .inputs = {},
  .outputs = {{"eta0", "3", "the leader's pose [x, y, psi]"},
              {"eta0_dot", "3", "its time derivative [R w cos(w t), R w sin(w t), w]"}},
  .make = [](const Params& p) -> std::unique_ptr<Block> {
    return std::make_unique<LeaderTrajectory>(p.scalar("radius", 4.0), p.scalar("rate", 0.1));
  },
})
// clang-format on

}  // namespace flotilla::blocks
