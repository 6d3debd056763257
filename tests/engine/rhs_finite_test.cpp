// The right-hand side's check of its derivatives: any NaN or infinity (whatever its sign
// or payload) is a failed evaluation, and every finite value, the largest and the
// smallest subnormal included, passes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "blocks/generic/constant.hpp"
#include "blocks/generic/integrator.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::rhs_finite_test {
namespace {

// Seven integrators, x_k' = c_k, with c_k = value at `index` and 1 elsewhere: the value
// at each position of the derivative vector (the check must look at all of them).
int rhs_flag(double value, int index) {
  constexpr int kStates = 7;
  DiagramBuilder b;
  for (int k = 0; k < kStates; ++k) {
    const std::string c = "c" + std::to_string(k), x = "x" + std::to_string(k);
    b.add(c, std::make_unique<blocks::Constant>(
                 Eigen::VectorXd::Constant(1, k == index ? value : 1.0)));
    b.add(x, std::make_unique<blocks::Integrator>(Eigen::VectorXd::Zero(1)));
    b.connect(c + ".y", x + ".u");
  }
  const System sys = std::move(b).build();
  Simulator sim(sys, SolverSettings{});
  std::vector<double> x(kStates, 0.0), xdot(kStates, 0.0);
  return sim.evaluate_rhs(0.0, x.data(), xdot.data());
}

double with_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

TEST(RhsFiniteCheck, EveryNanAndInfinityFailsAtEveryPosition) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        -std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::signaling_NaN(),
                        with_bits(0x7ff0000000000001ULL),  // the smallest NaN payload
                        with_bits(0xfff8000000000123ULL),  // a negative NaN with a payload
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double v : bad)
    for (int index : {0, 3, 6}) EXPECT_EQ(rhs_flag(v, index), 1) << v << " at " << index;
}

TEST(RhsFiniteCheck, EveryFiniteValuePasses) {
  const double good[] = {0.0,
                         -0.0,
                         std::numeric_limits<double>::max(),
                         -std::numeric_limits<double>::max(),
                         std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::min(),
                         with_bits(0x7fefffffffffffffULL)};  // the exponent one below all ones
  for (double v : good)
    for (int index : {0, 6}) EXPECT_EQ(rhs_flag(v, index), 0) << v << " at " << index;
}

}  // namespace
}  // namespace flotilla::rhs_finite_test
