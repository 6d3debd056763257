// The blocks whose outputs the simulator's loops compute themselves instead of calling the
// block: a signed sum (signed_sum.hpp: a scalar Gain, a Sum) and a plain integrator's
// y = x and xdot = u (Block::is_plain_integrator).
#include <algorithm>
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

// Whether a block is a plain integrator, checked against its ports: one output and a first
// input of its continuous state's width, no discrete state (a programming error otherwise).
bool checked_plain_integrator(const SystemBlock& sb) {
  const Block& b = *sb.block;
  if (!b.is_plain_integrator()) return false;
  const int n = b.continuous_state_size();
  const bool fits = n > 0 && b.output_ports().size() == 1 && !b.outputs_per_port() &&
                    b.output_ports()[0].width == n && !b.input_ports().empty() &&
                    b.input_ports()[0].width == n && b.discrete_state_size() == 0;
  if (!fits)
    throw std::logic_error("block '" + sb.name + "' (" + sb.type +
                           ") declares itself a plain integrator but its ports do not fit");
  return true;
}

}  // namespace

void Simulator::bind_plain_integrators(const std::vector<int>& layout) {
  const auto& blocks = system_.blocks();
  state_copy_of_.assign(blocks.size(), -1);
  state_copies_.clear();
  for (int b : layout) {
    if (!checked_plain_integrator(blocks[b])) continue;
    state_copy_of_[b] = static_cast<int>(state_copies_.size());
    state_copies_.push_back(
        {output_slices_[b][0].data, &shared_, blocks[b].state_offset, output_slices_[b][0].size});
  }
}

void Simulator::bind_signed_sums(const std::vector<int>& layout) {
  const auto& blocks = system_.blocks();
  signed_sum_of_.assign(blocks.size(), -1);
  signed_sums_.clear();
  signed_sum_signs_.clear();
  // The calls and their signs in the loops' order, the signs in the simulator's own
  // storage: a sign read from its block misses the cache on every Sum of a large diagram
  // (the blocks lie wherever the loader allocated them).
  std::vector<std::optional<SignedSum>> sums(blocks.size());
  std::size_t sign_count = 0;
  for (int b : layout) {
    sums[b] = checked_signed_sum(blocks[b]);
    if (sums[b]) sign_count += sums[b]->later_signs.size();
  }
  signed_sum_signs_.reserve(sign_count);  // the calls point into it: no reallocation
  for (int b : layout) {
    const std::optional<SignedSum>& sum = sums[b];
    if (!sum) continue;
    signed_sum_of_[b] = static_cast<int>(signed_sums_.size());
    const char* signs = signed_sum_signs_.data() + signed_sum_signs_.size();
    signed_sum_signs_.insert(signed_sum_signs_.end(), sum->later_signs.begin(),
                             sum->later_signs.end());
    signed_sums_.push_back({output_slices_[b][0].data, input_slices_[b].data(), signs,
                            sum->first_factor, static_cast<int>(input_slices_[b].size()),
                            output_slices_[b][0].size});
  }
  // The StepCalls made from here on point into signed_sums_: only refresh_inline_calls
  // changes it after this, in place.
}

// After the System's blocks were replaced by blocks of the same structure (a sweep's next
// case): the factors and signs are the new blocks'.
void Simulator::refresh_inline_calls() {
  const auto& blocks = system_.blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (checked_plain_integrator(blocks[b]) != (state_copy_of_[b] >= 0))
      throw std::logic_error("block '" + blocks[b].name +
                             "' changed whether it is a plain integrator");
    const std::optional<SignedSum> sum = checked_signed_sum(blocks[b]);
    const int k = signed_sum_of_[b];
    if (sum.has_value() != (k >= 0))
      throw std::logic_error("block '" + blocks[b].name + "' changed whether it is a signed sum");
    if (!sum) continue;
    SignedSumCall& call = signed_sums_[static_cast<std::size_t>(k)];
    if (sum->later_signs.size() != static_cast<std::size_t>(call.count - 1))
      throw std::logic_error("block '" + blocks[b].name + "' changed its signed sum's terms");
    call.first_factor = sum->first_factor;
    // The call's signs are the simulator's copy (bind_signed_sums), overwritten in place.
    char* signs = signed_sum_signs_.data() + (call.later_signs - signed_sum_signs_.data());
    std::copy(sum->later_signs.begin(), sum->later_signs.end(), signs);
  }
}

}  // namespace flotilla
