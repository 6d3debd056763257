#include "framework/engine/step_calls.hpp"

namespace flotilla {

std::vector<StepCall> step_calls(const System& system, std::span<const Context* const> contexts,
                                 const std::vector<OutputStep>& steps) {
  std::vector<StepCall> calls;
  calls.reserve(steps.size());
  for (const OutputStep& step : steps) {
    const SystemBlock& sb = system.blocks()[static_cast<std::size_t>(step.block)];
    calls.push_back({sb.block.get(), contexts[static_cast<std::size_t>(step.block)], step.port,
                     step.block, sb.sample_time_index, sb.block->is_discrete()});
  }
  return calls;
}

std::vector<DerivativeCall> derivative_calls(const System& system,
                                             std::span<const Context* const> contexts,
                                             const std::vector<int>& blocks) {
  std::vector<DerivativeCall> calls;
  calls.reserve(blocks.size());
  for (int b : blocks) {
    const SystemBlock& sb = system.blocks()[static_cast<std::size_t>(b)];
    calls.push_back({sb.block.get(), contexts[static_cast<std::size_t>(b)], sb.state_offset,
                     sb.block->continuous_state_size(), b});
  }
  return calls;
}

}  // namespace flotilla
