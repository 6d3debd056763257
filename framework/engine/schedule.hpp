#pragma once
// The third stage of DiagramBuilder::build(): the order in which outputs are
// computed. The scheduling nodes are one per output port for subsystem ports and
// for blocks that declared outputs per port, one per block otherwise (its outputs
// computed together; blocks without outputs get one too). A node waits for the
// drivers of the inputs its outputs feed directly through; in the initialisation
// order, a block whose initial state comes from its inputs waits for all its inputs.
// Ties are broken by node number, that is by the order the blocks were added.
#include <vector>

#include "framework/engine/flat_diagram.hpp"

namespace flotilla {

// Entry `entry` computes output `port`, or all its outputs when port < 0.
struct ScheduleNode {
  int entry = -1;
  int port = -1;
};

struct Schedule {
  std::vector<ScheduleNode> execution_order;       // while simulating
  std::vector<ScheduleNode> initialization_order;  // the pass that sets the initial states
};

// Throws DiagramError for an algebraic loop (or, in the initialisation order, an
// initialisation loop), naming every connection of one cycle.
Schedule schedule(const std::vector<DiagramEntry>& entries, const Drivers& drivers);

}  // namespace flotilla
