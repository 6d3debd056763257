#include "framework/engine/buffer_layout.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

namespace flotilla {

namespace {

// The buffers are laid out with int offsets: refuses sizes that would overflow them or
// exhaust memory (2^27 doubles, 1 GiB, per buffer).
void check_buffer_sizes(const std::vector<DiagramEntry>& entries) {
  constexpr std::int64_t kMaxValues = std::int64_t{1} << 27;
  std::int64_t signal_values = 0, state_values = 0;
  for (const auto& e : entries) {
    if (e.is_port) continue;
    for (const auto& p : e.block->output_ports()) signal_values += p.width;
    state_values += e.block->continuous_state_size() + e.block->discrete_state_size();
  }
  if (signal_values > kMaxValues || state_values > kMaxValues)
    throw DiagramError("the diagram needs " + std::to_string(signal_values) +
                       " signal values and " + std::to_string(state_values) + " states; at most " +
                       std::to_string(kMaxValues) + " of each fit in memory");
}

// Follows subsystem ports through to the leaf output that drives them.
PortId leaf_driver(const std::vector<DiagramEntry>& entries, const Drivers& drivers, PortId id) {
  while (entries[id.entry].is_port) id = drivers[id.entry][0];
  return id;
}

// The leaf blocks (without their Block yet) with their output and state offsets and
// sample times; system_index[entry] is the leaf's index among them (-1 for ports).
void lay_out_blocks(const std::vector<DiagramEntry>& entries, SystemBlueprint& bp,
                    std::vector<int>& system_index) {
  system_index.assign(entries.size(), -1);
  bp.blocks.reserve(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const DiagramEntry& e = entries[i];
    if (e.is_port) continue;
    system_index[i] = static_cast<int>(bp.blocks.size());
    SystemBlock sb;  // its name, type and state options are moved in by lay_out_buffers
    sb.origin = e.origin.text();
    sb.state_offset = bp.state_size;
    sb.discrete_offset = bp.discrete_size;
    bp.state_size += e.block->continuous_state_size();
    bp.discrete_size += e.block->discrete_state_size();
    for (const auto& p : e.block->output_ports()) {
      sb.output_offsets.push_back(bp.signal_size);
      bp.signal_size += p.width;
    }
    if (const auto& st = e.block->sample_time()) {
      auto it = std::find(bp.sample_times.begin(), bp.sample_times.end(), *st);
      sb.sample_time_index = static_cast<int>(it - bp.sample_times.begin());
      if (it == bp.sample_times.end()) bp.sample_times.push_back(*st);
    }
    bp.blocks.push_back(std::move(sb));
  }
}

// Each leaf block's input offsets and sources, and every output's signal name (leaf
// outputs, and subsystem ports by their own names), through ports to the leaf drivers.
void lay_out_inputs_and_names(const std::vector<DiagramEntry>& entries, const Drivers& drivers,
                              const std::vector<int>& system_index, SystemBlueprint& bp) {
  auto offset_of = [&](PortId leaf) {
    return bp.blocks[system_index[leaf.entry]].output_offsets[leaf.port];
  };
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].is_port) continue;
    SystemBlock& sb = bp.blocks[system_index[i]];
    for (const PortId& d : drivers[i]) {
      const PortId leaf = leaf_driver(entries, drivers, d);
      sb.input_offsets.push_back(offset_of(leaf));
      sb.input_sources.push_back(port_label(entries, leaf, true));
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& outs = entries[i].block->output_ports();
    for (int p = 0; p < static_cast<int>(outs.size()); ++p) {
      const PortId leaf = leaf_driver(entries, drivers, {static_cast<int>(i), p});
      bp.signal_names[entries[i].name + "." + outs[p].name] = {offset_of(leaf), outs[p].width};
    }
  }
}

// The schedule's nodes as steps of the System's blocks, subsystem ports left out.
std::vector<OutputStep> to_steps(const std::vector<DiagramEntry>& entries,
                                 const std::vector<int>& system_index,
                                 const std::vector<ScheduleNode>& order) {
  std::vector<OutputStep> steps;
  for (const ScheduleNode& node : order) {
    if (entries[node.entry].is_port) continue;
    steps.push_back({system_index[node.entry], node.port});
  }
  return steps;
}

}  // namespace

SystemBlueprint lay_out_buffers(std::vector<DiagramEntry>& entries, const Drivers& drivers,
                                const Schedule& schedule) {
  check_buffer_sizes(entries);
  for (const auto& e : entries)
    if (!e.is_port) {
      e.block->check_declarations(e.name, e.origin);
      check_state_options(e.state_options, e.block->continuous_state_size(), e.name, e.origin);
      if (!e.state_options.zero_crossing_detection && e.block->zero_crossing_count() == 0)
        throw DiagramError(e.origin, "block '" + e.name +
                                         "' has no zero crossings: \"zero_crossing_detection\" "
                                         "applies to blocks that have (flotilla blocks TYPE)");
    }
  SystemBlueprint bp;
  std::vector<int> system_index;
  lay_out_blocks(entries, bp, system_index);
  lay_out_inputs_and_names(entries, drivers, system_index, bp);
  bp.execution_order = to_steps(entries, system_index, schedule.execution_order);
  bp.initialization_order = to_steps(entries, system_index, schedule.initialization_order);
  // The entries are spent: their blocks, names, types and state options move over.
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].is_port) continue;
    SystemBlock& sb = bp.blocks[system_index[i]];
    sb.block = std::move(entries[i].block);
    sb.name = std::move(entries[i].name);
    sb.type = std::move(entries[i].type);
    sb.state_options = std::move(entries[i].state_options);
  }
  return bp;
}

}  // namespace flotilla
