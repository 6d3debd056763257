#pragma once
// The block of the test plugins and of the plugin benchmark: a first-order lag,
//   T x' = K u - x,   y = x,   x(0) = x0,
// element-wise on signals of `width`. Its step response from rest is
// y(t) = K u (1 - exp(-t / T)). Header-only, so that the same code is compiled into a
// plugin (tests/plugins/test_plugin.cpp) and into the benchmark (bench/plugin_comparison.cpp).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "framework/engine/block.hpp"
#include "framework/engine/registry.hpp"

namespace flotilla::test_plugin {

class FirstOrderLag final : public Block {
 public:
  FirstOrderLag(double gain, double time_constant, double initial, int width)
      : gain_(gain), inverse_time_constant_(1.0 / time_constant), initial_(initial) {
    declare_input("u", width);
    declare_output("y", width, false);
    declare_continuous_state(width);
    declare_state_coupling(StateCoupling::kDiagonal);
  }

  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.state(); }

  void derivatives(const Context& ctx, VectorMap xdot) const override {
    xdot = inverse_time_constant_ * (gain_ * ctx.input(0) - ctx.state());
  }

  void initial_conditions(const Context& /*ctx*/, VectorMap x0, VectorMap /*xd0*/) const override {
    x0.setConstant(initial_);
  }

 private:
  double gain_;
  double inverse_time_constant_;
  double initial_;
};

// The lag's block type, registered under `name`.
inline BlockType first_order_lag_type(const std::string& name) {
  return BlockType{.name = name,
                   .category = "test",
                   .summary = "T x' = K u - x, y = x (a first-order lag)",
                   .params = {{"gain", "number", "1", "the gain K"},
                              {"time_constant", "number", "", "the time constant T > 0"},
                              {"initial", "number", "0", "x(0)"},
                              {"width", "integer", "1", "the width of u and y"}},
                   .inputs = {{"u", "width", "input"}},
                   .outputs = {{"y", "width", "the state x"}},
                   .make = [](const Params& p) -> std::unique_ptr<Block> {
                     const double time_constant = p.scalar("time_constant");
                     if (!(time_constant > 0)) throw p.error("time_constant", "must be > 0");
                     return std::make_unique<FirstOrderLag>(p.scalar("gain", 1.0), time_constant,
                                                            p.scalar("initial", 0.0),
                                                            p.width("width", 1));
                   }};
}

}  // namespace flotilla::test_plugin
