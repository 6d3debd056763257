#pragma once
// The last stage of DiagramBuilder::build(): lays out the buffers of the built
// System. Each leaf output gets its place in the signal buffer, each block its
// continuous and discrete states, in the order the blocks were added; subsystem
// ports are removed, their consumers reading the leaf output that drives them.
#include <vector>

#include "framework/engine/flat_diagram.hpp"
#include "framework/engine/schedule.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

// Moves the leaf blocks out of `entries` into the blueprint, with their offsets, the
// sample times, the signal names and both orders. Throws DiagramError, before
// allocating anything, for a diagram whose buffers would not fit (2^27 values each),
// then for the first block whose declarations conflict (Block::check_declarations).
SystemBlueprint lay_out_buffers(std::vector<DiagramEntry>& entries, const Drivers& drivers,
                                const Schedule& schedule);

}  // namespace flotilla
