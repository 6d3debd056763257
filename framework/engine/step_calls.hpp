#pragma once
// The simulator's loops as flat arrays: each entry holds what one call touches (the block,
// its context, the port), so a loop over them does not go through the System's block table.
// A diagram of 10^5 blocks does not fit in cache: every pointer chased per block is a miss.
#include <span>
#include <vector>

#include "framework/engine/block.hpp"
#include "framework/engine/signed_sum.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

// A plain integrator's output (Block::is_plain_integrator), y = x: its part of the
// continuous state the integrator hands over, copied.
struct StateCopyCall {
  double* y = nullptr;
  const SharedValues* shared = nullptr;
  int state_offset = 0;
  int width = 0;

  void run() const {
    const double* x = shared->continuous_state + state_offset;
    for (int k = 0; k < width; ++k) y[k] = x[k];
  }
};

// One output computation: block->outputs(*context), or block->output(*context, port).
// It holds the System's Block: after the System's blocks are replaced (take_blocks_from,
// in a sweep), Simulator::rebind points the calls at the new ones.
struct StepCall {
  const Block* block = nullptr;
  const Context* context = nullptr;
  int port = -1;  // -1: all of the block's outputs
  int index = 0;  // the block's index in the System
  int rate = -1;  // its sample time index; -1 if it is continuous
  bool discrete = false;
  // The block's output as a signed sum the loop computes itself (signed_sum.hpp), or null.
  const SignedSumCall* sum = nullptr;
  // The block's output as a copy of its state (a plain integrator), or null.
  const StateCopyCall* state_copy = nullptr;

  void run() const {
    if (sum != nullptr)
      sum->run();
    else if (state_copy != nullptr)
      state_copy->run();
    else if (port < 0)
      block->outputs(*context);
    else
      block->output(*context, port);
  }
};

// One block's state derivatives, into xdot[state_offset, state_offset + state_size).
struct DerivativeCall {
  const Block* block = nullptr;
  const Context* context = nullptr;
  int state_offset = 0;
  int state_size = 0;
  int index = 0;  // the block's index in the System
  // A plain integrator's input (Block::is_plain_integrator), copied: xdot = u; or null
  // (the block is called). The input's slice, which a linearization may re-point.
  const Slice* copied_input = nullptr;

  void run(double* xdot) const {
    if (copied_input == nullptr) {
      block->derivatives(*context, VectorMap(xdot + state_offset, state_size));
      return;
    }
    const double* u = copied_input->data;
    double* d = xdot + state_offset;
    for (int k = 0; k < state_size; ++k) d[k] = u[k];
  }
};

// `steps` as calls; contexts[b] is block b's.
std::vector<StepCall> step_calls(const System& system, std::span<const Context* const> contexts,
                                 const std::vector<OutputStep>& steps);
// The derivatives of `blocks` (indices), in that order.
std::vector<DerivativeCall> derivative_calls(const System& system,
                                             std::span<const Context* const> contexts,
                                             const std::vector<int>& blocks);

}  // namespace flotilla
