#pragma once
// A signed sum of a block's inputs, element-wise over its width:
//
//   y = first_factor * u_1,  then  y += u_i  ('+')  or  y -= u_i  ('-'),  i = 2, 3, ...
//
// what a scalar Gain (y = k u) and a Sum (y = s_1 u_1 + s_2 u_2 + ...) compute. A block
// whose outputs() computes exactly this, in this order, may say so (Block::signed_sum);
// the simulator's loops then compute its output themselves, by the same operations in the
// same order (to the bit), without a virtual call, a context or an Eigen map: in a diagram
// of 10^5 small blocks that is most of the memory a right-hand side reads
// (docs/performance.md).
#include <string_view>

#include "framework/engine/context.hpp"

namespace flotilla {

struct SignedSum {
  double first_factor = 1.0;     // y = first_factor * u_1
  std::string_view later_signs;  // '+' or '-' for inputs 2, 3, ... (in the block's storage)
};

// One block's SignedSum on its signals: its output's values and its context's input
// slices (which a linearization points at perturbed values and back).
struct SignedSumCall {
  double* y = nullptr;
  const Slice* inputs = nullptr;      // `count` of them
  const char* later_signs = nullptr;  // count - 1 of them (the simulator's copy)
  double first_factor = 1.0;
  int count = 0;
  int width = 0;

  void run() const {
    const double* u = inputs[0].data;
    for (int k = 0; k < width; ++k) y[k] = first_factor * u[k];
    for (int i = 1; i < count; ++i) {
      u = inputs[i].data;
      if (later_signs[i - 1] == '-')
        for (int k = 0; k < width; ++k) y[k] -= u[k];
      else
        for (int k = 0; k < width; ++k) y[k] += u[k];
    }
  }
};

}  // namespace flotilla
