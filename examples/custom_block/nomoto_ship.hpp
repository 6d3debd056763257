#pragma once
// A ship's heading dynamics, Nomoto's first-order model (Fossen, Handbook of Marine Craft
// Hydrodynamics and Motion Control, 2011, eq. 7.29):
//
//   T r' + r = K delta,    psi' = r,
//
// with the rudder angle delta [rad] as input, the yaw rate r [rad/s] and the heading psi
// [rad] as states and outputs, K [1/s] the rudder gain and T [s] the time constant.
#include "framework/engine/block.hpp"
#include "framework/engine/registry.hpp"

namespace ship {

class NomotoShip final : public flotilla::Block {
 public:
  NomotoShip(double gain, double time_constant, double heading0, double yaw_rate0);

  void outputs(const flotilla::Context& ctx) const override;
  void derivatives(const flotilla::Context& ctx, flotilla::VectorMap xdot) const override;
  void initial_conditions(const flotilla::Context& ctx, flotilla::VectorMap x0,
                          flotilla::VectorMap xd0) const override;

 private:
  double gain_;
  double time_constant_;
  double heading0_;
  double yaw_rate0_;
};

// NomotoShip's block type: its documentation (what `flotilla blocks` prints) and factory.
flotilla::BlockType nomoto_ship_type();

}  // namespace ship
