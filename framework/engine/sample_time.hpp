#pragma once
#include <cstdint>

namespace flotilla {

// A discrete sample time [period, offset]: the block's hits are at
// t_k = offset + k * period for integer k >= 0, computed from the integer k,
// never accumulated (floating-point drift is what breaks multirate timing).
struct SampleTime {
  double period = 0.0;
  double offset = 0.0;

  double hit(std::int64_t k) const { return offset + static_cast<double>(k) * period; }
  bool operator==(const SampleTime&) const = default;
};

}  // namespace flotilla
