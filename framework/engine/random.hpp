#pragma once
// The platform-independent random numbers of Flotilla (docs/scenario.md, section 2).
//
// std::normal_distribution is implementation-defined, so noise is drawn from
// this generator instead, fixed bit for bit:
//
//   SplitMix64, state s (uint64):
//     s += 0x9E3779B97F4A7C15; z = s;
//     z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9; z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
//     return z ^ (z >> 31)
//   uniform in (0, 1]:  u = ((next() >> 11) + 1) * 2^-53
//   standard normal (Box-Muller, cosine branch, a fresh pair of uniforms each time):
//     u1 = uniform(); u2 = uniform(); n = sqrt(-2 ln u1) * cos(2 pi u2)
//
// The integer stream is exact on every platform. The normals go through std::log,
// std::sqrt and std::cos: sqrt is correctly rounded everywhere, log and cos are
// within an ulp or so on every mainstream libm.
//
// SplitMix64's state after m calls is seed + m * 0x9E3779B97F4A7C15 (mod 2^64), so
// the m-th value of the stream is a pure function of (seed, m). Besides the
// stateful SplitMix64, the counter-based functions below give any draw directly,
// which lets a block compute its sample k from k alone, with no mutable state.
// Their `index` is 0-based: the number of draws of that kind made before it.
#include <cmath>
#include <cstdint>

namespace flotilla {

namespace random_detail {

inline constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;

// The output function of SplitMix64, applied to the state after the increment.
constexpr std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// ((bits >> 11) + 1) * 2^-53, in (0, 1]: exact, 2^53 equally spaced values.
constexpr double to_uniform(std::uint64_t bits) {
  return static_cast<double>((bits >> 11) + 1) * 0x1.0p-53;
}

inline double box_muller(double u1, double u2) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace random_detail

// The value that call number index + 1 to SplitMix64(seed).next() returns.
constexpr std::uint64_t splitmix64_at(std::uint64_t seed, std::uint64_t index) {
  return random_detail::mix(seed + (index + 1) * random_detail::kGamma);
}

// The value that call number index + 1 to SplitMix64(seed).uniform() returns.
constexpr double uniform_at(std::uint64_t seed, std::uint64_t index) {
  return random_detail::to_uniform(splitmix64_at(seed, index));
}

// The value that call number index + 1 to SplitMix64(seed).normal() returns: it is made
// from the uniforms of indices 2 index and 2 index + 1.
inline double normal_at(std::uint64_t seed, std::uint64_t index) {
  return random_detail::box_muller(uniform_at(seed, 2 * index), uniform_at(seed, 2 * index + 1));
}

// The stateful generator. uniform() and normal() consume one and two values of next().
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  constexpr std::uint64_t next() {
    state_ += random_detail::kGamma;
    return random_detail::mix(state_);
  }
  constexpr double uniform() { return random_detail::to_uniform(next()); }
  double normal() {
    const double u1 = uniform();
    const double u2 = uniform();
    return random_detail::box_muller(u1, u2);
  }

  constexpr std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

}  // namespace flotilla
