// Which output steps a set of readers needs: the right-hand side's (the derivatives'), the
// zero crossings', an output row's (the log's columns).
#include <algorithm>
#include <vector>

#include "framework/engine/simulator.hpp"

namespace flotilla {

namespace {

// Walks `steps` backwards from the ports marked in `read` (read[block][port]): a step is
// kept when one of its ports is read, and then the inputs it feeds through are read too.
std::vector<OutputStep> keep_read_steps(const System& system, const std::vector<OutputStep>& steps,
                                        const std::vector<OutputStep>& writer,
                                        std::vector<std::vector<char>>& read) {
  const auto& blocks = system.blocks();
  std::vector<OutputStep> kept;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    const Block& block = *blocks[it->block].block;
    const int ports = static_cast<int>(block.output_ports().size());
    const int first = it->port >= 0 ? it->port : 0;
    const int last = it->port >= 0 ? it->port + 1 : ports;
    bool is_read = false;
    for (int p = first; p < last; ++p) is_read = is_read || read[it->block][p] != 0;
    if (!is_read) continue;
    kept.push_back(*it);
    for (int p = first; p < last; ++p)
      for (int i : block.output_ports()[p].feedthrough_inputs) {
        const SystemBlock& sb = blocks[it->block];
        for (int k = 0; k < sb.block->input_ports()[i].width; ++k) {
          const OutputStep& w = writer[sb.input_offsets[i] + k];
          if (w.block >= 0) read[w.block][w.port] = 1;
        }
      }
  }
  std::reverse(kept.begin(), kept.end());
  return kept;
}

std::vector<std::vector<char>> no_port_read(const System& system) {
  std::vector<std::vector<char>> read(system.blocks().size());
  for (std::size_t b = 0; b < system.blocks().size(); ++b)
    read[b].assign(system.blocks()[b].block->output_ports().size(), 0);
  return read;
}

}  // namespace

// The steps of `steps` (continuous blocks, in execution order) whose outputs the blocks
// marked in `readers` read (those with state: their derivatives; those with surfaces:
// their zero crossings), directly or through other outputs: walking backwards from the
// readers' inputs, a step is kept when one of its ports is read, and then the inputs it
// feeds through are read too. A step that computes all its block's ports reads the inputs
// of every port.
std::vector<OutputStep> steps_read_by(const System& system, const std::vector<OutputStep>& steps,
                                      const std::vector<char>& readers) {
  const auto& blocks = system.blocks();
  const std::vector<OutputStep> writer = system.signal_writers();
  std::vector<std::vector<char>> read = no_port_read(system);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (readers[b] == 0) continue;
    const SystemBlock& sb = blocks[b];
    for (std::size_t i = 0; i < sb.input_offsets.size(); ++i)
      for (int k = 0; k < sb.block->input_ports()[i].width; ++k) {
        const OutputStep& w = writer[sb.input_offsets[i] + k];
        if (w.block >= 0) read[w.block][w.port] = 1;
      }
  }
  return keep_read_steps(system, steps, writer, read);
}

std::vector<OutputStep> steps_for_columns(const System& system,
                                          const std::vector<OutputStep>& steps,
                                          const std::vector<LogColumn>& columns) {
  const std::vector<OutputStep> writer = system.signal_writers();
  std::vector<std::vector<char>> read = no_port_read(system);
  for (const LogColumn& c : columns) {
    const OutputStep& w = writer[c.offset];
    if (w.block >= 0) read[w.block][w.port] = 1;
  }
  return keep_read_steps(system, steps, writer, read);
}

}  // namespace flotilla
