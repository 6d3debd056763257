#pragma once
// Says which blocks and states are behind an integration failure, in the words of the
// diagram: the first block whose output is not finite, the states that grow without
// bound, or the states whose error estimates held the step down.
#include <span>
#include <string>

#include "framework/engine/error.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

// Where the right-hand side last became non-finite: the first block (in execution order)
// with a non-finite output, or else the first block with a non-finite derivative.
struct NonFiniteSource {
  int block = -1;  // -1: never seen
  int port = -1;   // the output port, or -1 for a derivative
  int element = 0;
  double value = 0.0;
  double time = 0.0;
};

// The sentence that follows the message of a failure at `time` (empty when there is
// nothing to add). `initial_state` is the state at `start_time`.
std::string explain_failure(const System& system, const FailedStep& failed, double time,
                            std::span<const double> initial_state, double start_time,
                            const NonFiniteSource& non_finite);

}  // namespace flotilla
