#pragma once
// The mathematics of a formation (docs/formations.md), without JSON: the communication graph
// (which neighbour and whether the leader each vessel receives), the formation offsets P_i
// on a circle or a grid, and the initial offsets delta_i drawn from the spec's seed.
#include <array>
#include <vector>

#include "generators/formation_spec.hpp"

namespace flotilla::generators {

// What vessel i (1-based) receives: at most one neighbour (0: none) and maybe the leader.
struct VesselLinks {
  int neighbor = 0;              // j with a_ij = 1, or 0
  bool receives_leader = false;  // a_i0 = 1
  int in_degree() const { return (neighbor > 0 ? 1 : 0) + (receives_leader ? 1 : 0); }  // a_id
};

// Entry i - 1 is vessel i's links. Throws DiagramError for a bad vessel count.
std::vector<VesselLinks> communication_graph(int vessels, Topology topology);

using Offset = std::array<double, 3>;  // [x, y, psi]

// The formation offsets P_i (entry i - 1), relative to the leader.
std::vector<Offset> formation_offsets(const FormationSpec& spec);
// The initial offsets delta_i (eta_i(0) = P_i + delta_i), from spec.seed.
std::vector<Offset> initial_offsets(const FormationSpec& spec);

}  // namespace flotilla::generators
