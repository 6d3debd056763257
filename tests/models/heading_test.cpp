// models::heading (models/rotation.hpp): the remembered (cos psi, sin psi) are, to the bit,
// std::cos and std::sin of the same psi, whatever the order of the headings asked for
// (repeats, headings that share a slot, signed zeros, NaNs, infinities), and per thread.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "models/rotation.hpp"

namespace flotilla::heading_test {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Asks for each psi in turn and counts the pairs that are not std::cos and std::sin's.
int mismatches(const std::vector<double>& headings) {
  int bad = 0;
  for (double psi : headings) {
    const models::Heading h = models::heading(psi);
    if (!same_bits(h.cos, std::cos(psi)) || !same_bits(h.sin, std::sin(psi))) ++bad;
    const Eigen::Matrix3d r = models::rotation(psi);
    if (!same_bits(r(0, 0), std::cos(psi)) || !same_bits(r(1, 0), std::sin(psi)) ||
        !same_bits(r(0, 1), -std::sin(psi)))
      ++bad;
  }
  return bad;
}

std::vector<double> random_headings(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  std::vector<double> few(12);
  for (double& psi : few) psi = angle(rng);
  std::uniform_int_distribution<std::size_t> pick(0, few.size() - 1);
  std::vector<double> headings;
  for (int k = 0; k < count; ++k) headings.push_back(k % 3 == 0 ? angle(rng) : few[pick(rng)]);
  return headings;
}

TEST(Heading, IsCosAndSinOfTheSameBits) {
  using limits = std::numeric_limits<double>;
  const double first = 0.3;
  const double next = std::nextafter(first, 1.0);  // one bit apart: may share a slot
  std::vector<double> headings = {0.0,
                                  -0.0,
                                  0.0,
                                  first,
                                  next,
                                  first,
                                  next,
                                  -2.5,
                                  1e10,
                                  -0.0,
                                  limits::infinity(),
                                  limits::quiet_NaN(),
                                  -limits::quiet_NaN(),
                                  0.0};
  // psi = k 2^-13 and k 2^-29 steps: bits that differ where the slot index reads them.
  for (int k = 0; k < 64; ++k) {
    headings.push_back(1.0 + k * std::ldexp(1.0, -13));
    headings.push_back(1.0 + k * std::ldexp(1.0, -29));
    headings.push_back(1.0);
  }
  EXPECT_EQ(mismatches(headings), 0);
  // A pair remembered for NaN is NaN; for psi = -0, sin is -0 (not the +0 of the first slot).
  EXPECT_TRUE(std::isnan(models::heading(limits::quiet_NaN()).cos));
  EXPECT_TRUE(std::signbit(models::heading(-0.0).sin));
  EXPECT_FALSE(std::signbit(models::heading(0.0).sin));
}

TEST(Heading, ManyHeadingsInAnyOrder) {
  EXPECT_EQ(mismatches(random_headings(7, 20000)), 0);
}

TEST(Heading, EachThreadRemembersItsOwn) {
  int bad[2] = {0, 0};
  std::thread a([&] { bad[0] = mismatches(random_headings(1, 200000)); });
  std::thread b([&] { bad[1] = mismatches(random_headings(2, 200000)); });
  a.join();
  b.join();
  EXPECT_EQ(bad[0], 0);
  EXPECT_EQ(bad[1], 0);
}

}  // namespace
}  // namespace flotilla::heading_test
