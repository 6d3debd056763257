// The blocks whose output the simulator's loops compute as a signed sum (signed_sum.hpp)
// instead of calling the block: a scalar Gain, a Sum.
#include <stdexcept>

#include "framework/engine/simulator.hpp"

namespace flotilla {

namespace {

// A block's SignedSum, checked against its ports: one output, an input per term, all of
// the output's width, no state. A block that claims one it does not have is a programming
// error (its outputs() would differ from the loop's), not a user's.
std::optional<SignedSum> checked_signed_sum(const SystemBlock& sb) {
  const Block& b = *sb.block;
  std::optional<SignedSum> sum = b.signed_sum();
  if (!sum) return sum;
  bool fits = b.output_ports().size() == 1 && !b.outputs_per_port() &&
              b.input_ports().size() == sum->later_signs.size() + 1 &&
              b.continuous_state_size() == 0 && b.discrete_state_size() == 0;
  for (const auto& in : b.input_ports()) fits = fits && in.width == b.output_ports()[0].width;
  for (char c : sum->later_signs) fits = fits && (c == '+' || c == '-');
  if (!fits)
    throw std::logic_error("block '" + sb.name + "' (" + sb.type +
                           ") declares a signed sum that does not fit its ports");
  return sum;
}

}  // namespace

void Simulator::bind_signed_sums() {
  const auto& blocks = system_.blocks();
  signed_sum_of_.assign(blocks.size(), -1);
  signed_sums_.clear();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::optional<SignedSum> sum = checked_signed_sum(blocks[b]);
    if (!sum) continue;
    signed_sum_of_[b] = static_cast<int>(signed_sums_.size());
    signed_sums_.push_back({output_slices_[b][0].data, input_slices_[b].data(),
                            sum->later_signs.data(), sum->first_factor,
                            static_cast<int>(input_slices_[b].size()), output_slices_[b][0].size});
  }
  // The StepCalls made from here on point into signed_sums_: only refresh_signed_sums
  // changes it after this, in place.
}

// After the System's blocks were replaced by blocks of the same structure (a sweep's next
// case): the factors and signs are the new blocks'.
void Simulator::refresh_signed_sums() {
  const auto& blocks = system_.blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::optional<SignedSum> sum = checked_signed_sum(blocks[b]);
    const int k = signed_sum_of_[b];
    if (sum.has_value() != (k >= 0))
      throw std::logic_error("block '" + blocks[b].name + "' changed whether it is a signed sum");
    if (!sum) continue;
    SignedSumCall& call = signed_sums_[static_cast<std::size_t>(k)];
    call.first_factor = sum->first_factor;
    call.later_signs = sum->later_signs.data();
  }
}

}  // namespace flotilla
