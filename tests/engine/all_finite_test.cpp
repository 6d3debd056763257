// all_finite (framework/engine/all_finite.hpp): the right-hand side's check of its
// derivatives, against std::isfinite for every special value at every position of arrays
// of every length from 0 to 40 (the vectorised body of 8 and its tail).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "framework/engine/all_finite.hpp"

namespace flotilla::all_finite_test {
namespace {

const std::vector<double>& values() {
  using limits = std::numeric_limits<double>;
  static const std::vector<double> v = {0.0,
                                        -0.0,
                                        1.0,
                                        -3.5,
                                        limits::max(),
                                        -limits::max(),
                                        limits::min(),
                                        limits::denorm_min(),
                                        -limits::denorm_min(),
                                        limits::infinity(),
                                        -limits::infinity(),
                                        limits::quiet_NaN(),
                                        -limits::quiet_NaN(),
                                        limits::signaling_NaN(),
                                        std::bit_cast<double>(0x7ff0000000000001ULL),   // NaN
                                        std::bit_cast<double>(0xfffffffffffffffULL),    // finite
                                        std::bit_cast<double>(0x7fefffffffffffffULL),   // max
                                        std::bit_cast<double>(0xffffffffffffffffULL)};  // NaN
  return v;
}

TEST(AllFinite, AgreesWithIsfiniteAtEveryPositionAndLength) {
  int checked = 0;
  for (std::size_t n = 0; n <= 40; ++n)
    for (double special : values())
      for (std::size_t at = 0; at < std::max<std::size_t>(n, 1); ++at) {
        std::vector<double> v(n, 0.25);
        if (n > 0) v[at] = special;
        const bool expected =
            std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        ASSERT_EQ(all_finite(v.data(), v.size()), expected)
            << "n = " << n << ", value " << special << " at " << at;
        ++checked;
      }
  EXPECT_GT(checked, 10000);
}

TEST(AllFinite, AnEmptyArrayIsFinite) {
  EXPECT_TRUE(all_finite(nullptr, 0));
}

TEST(AllFinite, SeesEveryNonFiniteValueAmongMany) {
  std::vector<double> v(515, -1e300);
  EXPECT_TRUE(all_finite(v.data(), v.size()));
  v[514] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(all_finite(v.data(), v.size()));
  v[514] = 2.0;
  v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(all_finite(v.data(), v.size()));
}

}  // namespace
}  // namespace flotilla::all_finite_test
