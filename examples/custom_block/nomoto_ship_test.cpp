// NomotoShip alone, through Flotilla's BlockHarness (Flotilla::testing): its equations at
// a state, its start, its parameters, and its open-loop response to a constant rudder
// against the closed form
//   r(t) = K delta (1 - exp(-t/T)),   psi(t) = K delta (t - T (1 - exp(-t/T))).
#include <gtest/gtest.h>

#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"
#include "framework/testing/block_harness.hpp"
#include "nomoto_ship.hpp"

namespace {

using flotilla::testing::BlockHarness;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(NomotoShip, DerivativesAreNomotosModel) {
  const ship::NomotoShip ship(0.5, 10.0, 0.0, 0.0);
  BlockHarness h(ship);
  h.set_state(vec({0.3, 0.02}));
  h.set_input("delta", vec({0.1}));
  const Eigen::VectorXd xdot = h.derivatives();
  EXPECT_DOUBLE_EQ(xdot[0], 0.02);                     // psi' = r
  EXPECT_DOUBLE_EQ(xdot[1], (0.5 * 0.1 - 0.02) / 10);  // r' = (K delta - r) / T
  EXPECT_DOUBLE_EQ(h.output("psi")[0], 0.3);
  EXPECT_DOUBLE_EQ(h.output("r")[0], 0.02);
}

TEST(NomotoShip, StartsAtItsInitialHeadingAndYawRate) {
  const ship::NomotoShip ship(0.5, 10.0, 1.25, -0.01);
  BlockHarness h(ship);
  const auto [x0, xd0] = h.initial_conditions();
  ASSERT_EQ(x0.size(), 2);
  EXPECT_EQ(x0[0], 1.25);
  EXPECT_EQ(x0[1], -0.01);
  EXPECT_EQ(xd0.size(), 0);
}

TEST(NomotoShip, ItsTypeRefusesANonPositiveTimeConstant) {
  const flotilla::BlockType type = ship::nomoto_ship_type();
  for (double t : {0.0, -1.0}) {
    const flotilla::Params params(flotilla::Json{{"K", 0.5}, {"T", t}}, "/blocks/0/params");
    try {
      type.make(params);
      ADD_FAILURE() << "T = " << t << " was accepted";
    } catch (const flotilla::DiagramError& e) {
      EXPECT_NE(std::string(e.what()).find("/blocks/0/params/T"), std::string::npos) << e.what();
    }
  }
  const flotilla::Params good(flotilla::Json{{"K", 0.5}, {"T", 10.0}}, "/blocks/0/params");
  EXPECT_EQ(type.make(good)->continuous_state_size(), 2);
}

// Classical RK4 on the harness's derivatives, h = 0.01 s over 30 s: its error is O(h^4),
// far below the tolerance of 1e-9 rad.
TEST(NomotoShip, ConstantRudderResponseMatchesTheClosedForm) {
  const double K = 0.5, T = 10.0, delta = 0.1, step = 0.01;
  const ship::NomotoShip ship(K, T, 0.0, 0.0);
  BlockHarness h(ship);
  h.set_input("delta", vec({delta}));
  Eigen::VectorXd x = vec({0.0, 0.0});
  const auto f = [&](const Eigen::VectorXd& state) {
    h.set_state(state);
    return Eigen::VectorXd(h.derivatives());
  };
  for (int n = 1; n <= 3000; ++n) {
    const Eigen::VectorXd k1 = f(x), k2 = f(x + step / 2 * k1), k3 = f(x + step / 2 * k2),
                          k4 = f(x + step * k3);
    x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (n % 500 != 0) continue;
    const double t = n * step;
    EXPECT_NEAR(x[1], K * delta * (1 - std::exp(-t / T)), 1e-9) << "r at t = " << t;
    EXPECT_NEAR(x[0], K * delta * (t - T * (1 - std::exp(-t / T))), 1e-9) << "psi at t = " << t;
  }
}

}  // namespace
