#include "framework/engine/system.hpp"

#include <charconv>
#include <utility>

#include "framework/engine/error.hpp"

namespace flotilla {

System::System(SystemBlueprint blueprint) : parts_(std::move(blueprint)) {
  for (std::size_t b = 0; b < parts_.blocks.size(); ++b)
    block_index_.emplace(parts_.blocks[b].name, static_cast<int>(b));
}

int System::find_block(const std::string& name) const {
  auto it = block_index_.find(name);
  return it == block_index_.end() ? -1 : it->second;
}

namespace {

bool parse_index(std::string_view text, int& out) {
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && out >= 0;
}

}  // namespace

SignalSlice System::signal(const std::string& reference) const {
  std::string base = reference;
  std::string range;
  if (const auto open = reference.find('['); open != std::string::npos) {
    if (reference.back() != ']')
      throw DiagramError("signal '" + reference + "': expected 'block.port[i]' or '[i:j]'");
    base = reference.substr(0, open);
    range = reference.substr(open + 1, reference.size() - open - 2);
  }
  auto it = parts_.signal_names.find(base);
  if (it == parts_.signal_names.end() && base.find('.') == std::string::npos) {
    // "block" alone: the block's only output.
    const std::string prefix = base + ".";
    int matches = 0;
    for (auto jt = parts_.signal_names.lower_bound(prefix);
         jt != parts_.signal_names.end() && jt->first.compare(0, prefix.size(), prefix) == 0; ++jt)
      if (jt->first.find('.', prefix.size()) == std::string::npos) {
        it = jt;
        ++matches;
      }
    if (matches > 1)
      throw DiagramError("signal '" + reference + "': block '" + base +
                         "' has several outputs; name one as 'block.port'");
    if (matches == 0) it = parts_.signal_names.end();
  }
  if (it == parts_.signal_names.end()) {
    const auto dot = base.rfind('.');
    const std::string block = dot == std::string::npos ? base : base.substr(0, dot);
    std::string ports;
    const std::string prefix = block + ".";
    for (auto jt = parts_.signal_names.lower_bound(prefix);
         jt != parts_.signal_names.end() && jt->first.compare(0, prefix.size(), prefix) == 0; ++jt)
      if (jt->first.find('.', prefix.size()) == std::string::npos)
        ports += (ports.empty() ? "" : ", ") + jt->first.substr(prefix.size());
    if (ports.empty()) throw DiagramError("signal '" + reference + "': no block '" + block + "'");
    throw DiagramError("signal '" + reference + "': block '" + block + "' has no output '" +
                       base.substr(dot + 1) + "' (its outputs: " + ports + ")");
  }
  SignalSlice slice = it->second;
  if (range.empty()) return slice;
  int first = 0;
  int last = 0;
  const auto colon = range.find(':');
  const bool ok = colon == std::string::npos
                      ? parse_index(range, first) && ((last = first + 1), true)
                      : parse_index(range.substr(0, colon), first) &&
                            parse_index(range.substr(colon + 1), last);
  if (!ok || first >= last || last > slice.width)
    throw DiagramError("signal '" + reference + "': index out of range for a port of width " +
                       std::to_string(slice.width) + " (indices are 0-based; [i] or [i:j])");
  return {slice.offset + first, last - first};
}

namespace {

// Why blocks a and b (same position in two builds) are not interchangeable, or "".
std::string structural_difference(const SystemBlock& a, const SystemBlock& b) {
  const Block& x = *a.block;
  const Block& y = *b.block;
  if (a.name != b.name) return "it is '" + b.name + "' in the other build";
  if (a.type != b.type) return "its type is " + b.type + " instead of " + a.type;
  if (x.input_ports().size() != y.input_ports().size() ||
      x.output_ports().size() != y.output_ports().size())
    return "its port count differs";
  for (std::size_t i = 0; i < x.input_ports().size(); ++i)
    if (x.input_ports()[i].width != y.input_ports()[i].width)
      return "input '" + x.input_ports()[i].name + "' has width " +
             std::to_string(y.input_ports()[i].width) + " instead of " +
             std::to_string(x.input_ports()[i].width);
  for (std::size_t i = 0; i < x.output_ports().size(); ++i) {
    if (x.output_ports()[i].width != y.output_ports()[i].width)
      return "output '" + x.output_ports()[i].name + "' has width " +
             std::to_string(y.output_ports()[i].width) + " instead of " +
             std::to_string(x.output_ports()[i].width);
    if (x.output_ports()[i].feedthrough_inputs != y.output_ports()[i].feedthrough_inputs)
      return "output '" + x.output_ports()[i].name + "' has another direct feedthrough";
  }
  if (x.continuous_state_size() != y.continuous_state_size())
    return "it has " + std::to_string(y.continuous_state_size()) +
           " continuous states instead of " + std::to_string(x.continuous_state_size());
  if (x.discrete_state_size() != y.discrete_state_size()) return "its discrete state size differs";
  if (x.sample_time() != y.sample_time()) return "its sample time differs";
  if (x.zero_crossing_count() != y.zero_crossing_count() || x.mode_size() != y.mode_size())
    return "its zero crossings or modes differ";
  if (x.state_coupling() != y.state_coupling() || x.outputs_per_port() != y.outputs_per_port() ||
      x.initial_state_from_inputs() != y.initial_state_from_inputs())
    return "its declared structure differs";
  // What the simulator's loops compute themselves instead of calling the block.
  const std::optional<SignedSum> sum_x = x.signed_sum();
  const std::optional<SignedSum> sum_y = y.signed_sum();
  if (sum_x.has_value() != sum_y.has_value() ||
      (sum_x && sum_x->later_signs.size() != sum_y->later_signs.size()) ||
      x.is_plain_integrator() != y.is_plain_integrator())
    return "what it computes differs in kind (a signed sum, a plain integrator)";
  if (a.input_offsets != b.input_offsets) return "its inputs are wired differently";
  return "";
}

}  // namespace

std::vector<OutputStep> System::signal_writers() const {
  std::vector<OutputStep> writers(static_cast<std::size_t>(parts_.signal_size), OutputStep{-1, -1});
  for (std::size_t b = 0; b < parts_.blocks.size(); ++b) {
    const auto& outs = parts_.blocks[b].block->output_ports();
    for (std::size_t p = 0; p < outs.size(); ++p)
      for (int k = 0; k < outs[p].width; ++k)
        writers[static_cast<std::size_t>(parts_.blocks[b].output_offsets[p] + k)] = {
            static_cast<int>(b), static_cast<int>(p)};
  }
  return writers;
}

void System::take_blocks_from(System&& other) {
  if (other.parts_.blocks.size() != parts_.blocks.size())
    throw DiagramError("the diagram has " + std::to_string(other.parts_.blocks.size()) +
                       " blocks with these parameters, " + std::to_string(parts_.blocks.size()) +
                       " without: parameters may not change its structure");
  for (std::size_t b = 0; b < parts_.blocks.size(); ++b) {
    const std::string why = structural_difference(parts_.blocks[b], other.parts_.blocks[b]);
    if (!why.empty())
      throw DiagramError("block '" + parts_.blocks[b].name + "' (" + parts_.blocks[b].origin +
                         ") changes structure with these parameters: " + why);
  }
  if (other.parts_.execution_order != parts_.execution_order ||
      other.parts_.sample_times != parts_.sample_times)
    throw DiagramError("the execution order or the sample times change with these parameters");
  for (std::size_t b = 0; b < parts_.blocks.size(); ++b) {
    parts_.blocks[b].block = std::move(other.parts_.blocks[b].block);
    parts_.blocks[b].state_options = std::move(other.parts_.blocks[b].state_options);
  }
}

}  // namespace flotilla
