#include "nomoto_ship.hpp"

#include <cmath>
#include <memory>

namespace ship {

// The state is [psi, r].
NomotoShip::NomotoShip(double gain, double time_constant, double heading0, double yaw_rate0)
    : gain_(gain), time_constant_(time_constant), heading0_(heading0), yaw_rate0_(yaw_rate0) {
  declare_input("delta", 1);
  declare_output("psi", 1, false);
  declare_output("r", 1, false);
  declare_continuous_state(2);
}

void NomotoShip::outputs(const flotilla::Context& ctx) const {
  ctx.output(0)[0] = ctx.state()[0];
  ctx.output(1)[0] = ctx.state()[1];
}

void NomotoShip::derivatives(const flotilla::Context& ctx, flotilla::VectorMap xdot) const {
  const double r = ctx.state()[1];
  const double delta = ctx.input(0)[0];
  xdot[0] = r;                                     // psi' = r
  xdot[1] = (gain_ * delta - r) / time_constant_;  // T r' + r = K delta
}

void NomotoShip::initial_conditions(const flotilla::Context& /*ctx*/, flotilla::VectorMap x0,
                                    flotilla::VectorMap /*xd0*/) const {
  x0[0] = heading0_;
  x0[1] = yaw_rate0_;
}

flotilla::BlockType nomoto_ship_type() {
  return {.name = "NomotoShip",
          .category = "marine",
          .summary = "a ship's heading, Nomoto's first-order model: T r' + r = K delta, psi' = r",
          .params = {{"K", "number", "", "the rudder gain K [1/s]"},
                     {"T", "number", "", "the time constant T > 0 [s]"},
                     {"psi0", "number", "0", "the heading at the start [rad]"},
                     {"r0", "number", "0", "the yaw rate at the start [rad/s]"}},
          .inputs = {{"delta", "1", "the rudder angle [rad]"}},
          .outputs = {{"psi", "1", "the heading [rad]"}, {"r", "1", "the yaw rate [rad/s]"}},
          .make = [](const flotilla::Params& p) -> std::unique_ptr<flotilla::Block> {
            const double time_constant = p.scalar("T");
            if (!(time_constant > 0) || !std::isfinite(time_constant))
              throw p.error("T", "the time constant must be a finite number > 0");
            return std::make_unique<NomotoShip>(p.scalar("K"), time_constant, p.scalar("psi0", 0.0),
                                                p.scalar("r0", 0.0));
          }};
}

}  // namespace ship
