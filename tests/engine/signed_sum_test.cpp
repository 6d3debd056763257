// Signed sums (framework/engine/signed_sum.hpp): a scalar Gain and a Sum say what they
// compute, the simulator's loops compute it without calling them, to the bit of what the
// blocks' outputs() compute, NaN payloads and signs, infinities and signed zeros included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "blocks/generic/clock.hpp"
#include "blocks/generic/constant.hpp"
#include "blocks/generic/gain.hpp"
#include "blocks/generic/sum.hpp"
#include "framework/engine/diagram_builder.hpp"
#include "framework/engine/simulator.hpp"

namespace flotilla::signed_sum_test {
namespace {

double with_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Values whose arithmetic has corner cases: NaNs (signed, with payloads), infinities,
// signed zeros, subnormals, the extremes, and ordinary numbers.
const std::vector<double>& special_values() {
  static const std::vector<double> v = {0.0,
                                        -0.0,
                                        1.0,
                                        -2.5,
                                        1e308,
                                        -1e308,
                                        std::numeric_limits<double>::denorm_min(),
                                        -std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        with_bits(0xfff8000000000123ULL),  // -NaN, a payload
                                        with_bits(0x7ff8000000000456ULL),
                                        0.1,
                                        -0.3};
  return v;
}

// Whether element k of two inputs or more is NaN or infinite: then two NaNs may meet in
// the sum (two inputs', or one input's and the one inf - inf makes).
bool two_not_finite(const std::vector<std::vector<double>>& u, int k) {
  int count = 0;
  for (const auto& ui : u) count += std::isfinite(ui[static_cast<std::size_t>(k)]) ? 0 : 1;
  return count >= 2;
}

// The block's output through outputs() and through its SignedSum, on the same inputs:
// every input element takes each special value against each other input's.
void expect_same_bits(const Block& block, int inputs, int width) {
  const std::optional<SignedSum> sum = block.signed_sum();
  ASSERT_TRUE(sum.has_value());
  const auto& values = special_values();
  std::vector<std::vector<double>> u(static_cast<std::size_t>(inputs),
                                     std::vector<double>(static_cast<std::size_t>(width)));
  std::vector<double> y_block(static_cast<std::size_t>(width)),
      y_loop(static_cast<std::size_t>(width));
  std::vector<Slice> in_slices;
  for (auto& ui : u) in_slices.push_back({ui.data(), width});
  const Slice out_slice{y_block.data(), width};
  const SharedValues shared;
  const Context ctx(&shared, in_slices, std::span<const Slice>(&out_slice, 1), 0, 0, 0, 0);
  const SignedSumCall call{y_loop.data(),     in_slices.data(), sum->later_signs.data(),
                           sum->first_factor, inputs,           width};
  std::size_t n = 0;
  for (std::size_t a = 0; a < values.size(); ++a)
    for (std::size_t b = 0; b < values.size(); ++b) {
      for (int i = 0; i < inputs; ++i)
        for (int k = 0; k < width; ++k)
          u[i][k] = values[(a + static_cast<std::size_t>(i) * b + static_cast<std::size_t>(k)) %
                           values.size()];
      std::fill(y_block.begin(), y_block.end(), 7.0);
      std::fill(y_loop.begin(), y_loop.end(), -7.0);
      block.outputs(ctx);
      call.run();
      for (int k = 0; k < width; ++k) {
        // To the bit, but for which NaN a sum of two NaNs keeps: IEEE 754 leaves it open,
        // and a compiler may order an addition's operands either way (GCC does at -O1:
        // -inf - (-inf) + NaN gave the generated NaN in one and the input's in the other).
        if (std::isnan(y_block[k]) && std::isnan(y_loop[k]) && two_not_finite(u, k)) continue;
        ASSERT_EQ(std::memcmp(&y_block[k], &y_loop[k], sizeof(double)), 0)
            << "values " << a << ", " << b << ", element " << k << ": " << y_block[k] << " against "
            << y_loop[k];
      }
      ++n;
    }
  EXPECT_EQ(n, values.size() * values.size());
}

TEST(SignedSum, ScalarGainIsKU) {
  const blocks::Gain gain(-2.5, 3);
  const auto sum = gain.signed_sum();
  ASSERT_TRUE(sum.has_value());
  EXPECT_EQ(sum->first_factor, -2.5);
  EXPECT_EQ(sum->later_signs, "");
  expect_same_bits(gain, 1, 3);
  expect_same_bits(blocks::Gain(0.1, 1), 1, 1);
}

TEST(SignedSum, MatrixGainIsNone) {
  const Eigen::MatrixXd k{{1.0, 2.0}, {3.0, 4.0}};
  EXPECT_FALSE(blocks::Gain(k).signed_sum().has_value());
}

TEST(SignedSum, SumIsItsSigns) {
  const blocks::Sum sum("-+-", 2);
  const auto s = sum.signed_sum();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->first_factor, -1.0);  // -u1 as (-1) u1: a NaN keeps its sign (sum.cpp)
  EXPECT_EQ(s->later_signs, "+-");
  expect_same_bits(sum, 3, 2);
  expect_same_bits(blocks::Sum("+", 4), 1, 4);
  expect_same_bits(blocks::Sum("++--+", 1), 5, 1);
}

// A block that says it is y = 2 u1 - u2 but whose outputs() writes NaN: the simulator's
// loops compute the signed sum, not outputs().
class SaysTwiceAMinusB final : public Block {
 public:
  SaysTwiceAMinusB() {
    declare_input("a", 1);
    declare_input("b", 1);
    declare_output("y", 1, true);
  }
  void outputs(const Context& ctx) const override {
    ctx.output(0)[0] = std::numeric_limits<double>::quiet_NaN();
  }
  std::optional<SignedSum> signed_sum() const override { return SignedSum{2.0, signs_}; }

 private:
  std::string signs_ = "-";
};

System clock_and_constant_into(std::unique_ptr<Block> block) {
  DiagramBuilder b;
  b.add("a", std::make_unique<blocks::Clock>());  // a = t: computed again at every row
  b.add("b", std::make_unique<blocks::Constant>(Eigen::VectorXd::Constant(1, 0.5)));
  b.add("f", std::move(block));
  b.connect("a.y", "f.a");
  b.connect("b.y", "f.b");
  return std::move(b).build();
}

TEST(SignedSum, TheSimulatorComputesItWithoutCallingTheBlock) {
  const System sys = clock_and_constant_into(std::make_unique<SaysTwiceAMinusB>());
  SolverSettings s;
  s.final_time = 0.2;
  s.output_interval = 0.1;
  Simulator sim(sys, s);
  MemorySink sink;
  const RunResult r = sim.run(resolve_log(sys, {{"y", "f.y"}}), sink);
  ASSERT_TRUE(ran_to_end(r.status)) << r.message;
  ASSERT_EQ(sink.column("y").size(), 3u);
  const auto& t = sink.times();
  const std::vector<double> y = sink.column("y");
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], 2.0 * t[i] - 0.5) << t[i];
}

// A signed sum that does not fit the block's ports (three terms, two inputs) is a
// programming error of the block, reported by name when the simulator is made.
class ClaimsTooManyTerms final : public Block {
 public:
  ClaimsTooManyTerms() {
    declare_input("a", 1);
    declare_input("b", 1);
    declare_output("y", 1, true);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.input(0); }
  std::optional<SignedSum> signed_sum() const override { return SignedSum{1.0, signs_}; }

 private:
  std::string signs_ = "++";
};

TEST(SignedSum, OneThatDoesNotFitThePortsIsRefused) {
  const System sys = clock_and_constant_into(std::make_unique<ClaimsTooManyTerms>());
  try {
    Simulator sim(sys, SolverSettings{});
    FAIL() << "made a simulator";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("block 'f'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flotilla::signed_sum_test
