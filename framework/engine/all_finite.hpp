#pragma once
// Whether every one of n doubles is finite (neither infinite nor NaN), without a branch per
// value: the right-hand side checks every derivative it returns, and std::isfinite in a
// loop that stops at the first bad value costs one compare and branch per state (0.3 us of
// the formation's 2.1 us evaluation of 515 states; this loop vectorises: 0.06 us).
//
// A double is not finite exactly when its 11 exponent bits are all ones; adding one to the
// exponent field then carries into the sign bit, and into it only then.
#include <bit>
#include <cstddef>
#include <cstdint>

namespace flotilla {

inline bool all_finite(const double* v, std::size_t n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
  constexpr std::uint64_t kExponentOne = 0x0010000000000000ULL;
  constexpr std::size_t kLanes = 8;  // independent ORs, so that the compiler vectorises
  std::uint64_t lanes[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (std::size_t j = 0; j < kLanes; ++j)
      lanes[j] |= (std::bit_cast<std::uint64_t>(v[i + j]) & kExponent) + kExponentOne;
  std::uint64_t carry = 0;
  for (; i < n; ++i) carry |= (std::bit_cast<std::uint64_t>(v[i]) & kExponent) + kExponentOne;
  for (std::uint64_t lane : lanes) carry |= lane;
  return (carry >> 63) == 0;
}

}  // namespace flotilla
