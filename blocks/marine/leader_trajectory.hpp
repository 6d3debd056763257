#pragma once
#include "framework/engine/block.hpp"

namespace flotilla::blocks {

// The leader n_0 of docs/scenario.md, section 4: a circle of radius R at angular rate w,
// starting at the origin heading along x, its heading unwrapped:
//   eta0(t)     = [R sin(w t), R - R cos(w t), w t]
//   eta0_dot(t) = [R w cos(w t), R w sin(w t), w]
// No inputs; outputs "eta0" (3) and "eta0_dot" (3).
class LeaderTrajectory final : public Block {
 public:
  static constexpr int kEta0 = 0, kEta0Dot = 1;  // outputs

  // radius >= 0, rate finite (negative: clockwise).
  explicit LeaderTrajectory(double radius = 4.0, double rate = 0.1);
  void outputs(const Context& ctx) const override;

 private:
  double radius_;
  double rate_;
};

}  // namespace flotilla::blocks
