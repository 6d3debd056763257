#pragma once
// A built diagram: the flattened leaf blocks, where each port's values live in
// the one contiguous signal buffer, where each block's states live in the state
// vectors, and two orders of output computation: the execution order (every
// output evaluation while simulating) and the initialisation order (the pass
// before the first step that sets the initial states, in which blocks whose
// initial state comes from their inputs wait for those inputs). Made from a
// SystemBlueprint by DiagramBuilder::build(), it is const structure that serves
// any number of simulations.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/engine/block.hpp"
#include "framework/engine/state_options.hpp"

namespace flotilla {

// One block of the flattened diagram.
struct SystemBlock {
  std::string name;    // full path, e.g. "vessel1/kinetics"
  std::string origin;  // where it was declared, e.g. "diagrams/a.json: /blocks/3"
  std::string type;    // registered type name ("" for blocks added from C++ without one)
  std::unique_ptr<Block> block;
  std::vector<int> input_offsets;   // per input port: offset of its driver in the signal buffer
  std::vector<int> output_offsets;  // per output port: offset in the signal buffer
  std::vector<std::string> input_sources;  // per input port: "block.port" that drives it
  int state_offset = 0;
  int discrete_offset = 0;
  int sample_time_index = -1;  // index into System::sample_times(), -1 if continuous
  StateOptions state_options;  // its continuous states' atol and nonnegative, if given
};

// One step of the execution order: block `block` computes output `port`, or all
// its outputs when port < 0.
struct OutputStep {
  int block = 0;
  int port = -1;
  bool operator==(const OutputStep&) const = default;
};

// A named signal (a whole port or one element of it) in the signal buffer.
struct SignalSlice {
  int offset = 0;
  int width = 0;
};

// Everything a System is made of, laid out by DiagramBuilder::build() (offsets in
// the blocks, orders by index into `blocks`).
struct SystemBlueprint {
  std::vector<SystemBlock> blocks;
  // Order of the outputs' computation while simulating: each output after the
  // outputs its direct feedthrough reads.
  std::vector<OutputStep> execution_order;
  // Order of the initialisation pass, in which blocks whose initial state comes
  // from their inputs act as direct feedthrough.
  std::vector<OutputStep> initialization_order;
  std::vector<SampleTime> sample_times;             // the distinct sample times, first use first
  std::map<std::string, SignalSlice> signal_names;  // every output port by "block.port"
  int signal_size = 0;
  int state_size = 0;
  int discrete_size = 0;
};

class System {
 public:
  System() = default;  // no blocks
  explicit System(SystemBlueprint blueprint);

  const std::vector<SystemBlock>& blocks() const { return parts_.blocks; }
  const std::vector<OutputStep>& execution_order() const { return parts_.execution_order; }
  const std::vector<OutputStep>& initialization_order() const {
    return parts_.initialization_order;
  }
  const std::vector<SampleTime>& sample_times() const { return parts_.sample_times; }

  int signal_size() const { return parts_.signal_size; }
  int state_size() const { return parts_.state_size; }
  int discrete_state_size() const { return parts_.discrete_size; }

  int find_block(const std::string& name) const;  // -1 if absent
  // Resolves "block.port", "block.port[i]" or "block.port[i:j]" (j exclusive), and
  // "block" for a block with one output; subsystem ports resolve through to their driver.
  // Throws DiagramError naming what was not found.
  SignalSlice signal(const std::string& reference) const;

  // For each element of the signal buffer, the block and output port that write it
  // (block -1 for an element no port writes).
  std::vector<OutputStep> signal_writers() const;

  // Takes the blocks of `other`, a build of the same diagram with other parameter values,
  // and their state options ("atol", "nonnegative"), keeping this System's structure
  // (buffers, offsets, execution order): what a sweep does between cases. Throws DiagramError
  // naming the first block whose structure (type, ports, widths, feedthrough, states, sample time)
  // differs; nothing is taken then.
  void take_blocks_from(System&& other);

 private:
  SystemBlueprint parts_;
  std::map<std::string, int> block_index_;  // index into parts_.blocks, by name
};

}  // namespace flotilla
