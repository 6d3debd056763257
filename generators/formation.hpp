#pragma once
// Formation diagrams of N vessels (docs/formations.md): a LeaderTrajectory block, N
// instances of diagrams/paper/subsystems/vessel.json wired by a communication graph
// (tree, chain or ring), the formation's offsets P_i on a circle or a grid, initial
// offsets delta_i drawn from a seed, and the log, solver and metrics sections of a
// runnable diagram. For five vessels, the default tree on the default circle is
// SCENARIO.md's graph and formation (only delta_i differ from diagrams/paper/formation.json).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/params.hpp"

namespace flotilla::generators {

enum class Topology { kTree, kChain, kRing };
enum class Layout { kCircle, kGrid };

std::string to_string(Topology topology);
std::string to_string(Layout layout);
Topology parse_topology(const std::string& name);  // throws DiagramError
Layout parse_layout(const std::string& name);      // throws DiagramError

// The distance between neighbouring slots of SCENARIO.md's five-vessel circle of radius 1,
// 2 sin(pi/5): with it, a circle of five vessels is the paper's.
double paper_spacing();

inline constexpr int kMaxVessels = 100000;
inline constexpr int kFullLogMaxVessels = 20;          // the default log detail's threshold
inline constexpr std::uint64_t kMaxSeed = 1ULL << 52;  // seed + index - 1 stays exact in a double
inline constexpr double kDeltaPositionRange = 0.6;     // |dx|, |dy| <= 0.6 (SCENARIO.md)
inline constexpr double kDeltaHeadingRange = 0.3;      // |dpsi| <= 0.3

struct FormationSpec {
  int vessels = 5;
  Topology topology = Topology::kTree;
  Layout layout = Layout::kCircle;
  double spacing = paper_spacing();  // circle: chord between neighbouring slots; grid: cell size
  std::uint64_t seed = 1;            // the initial offsets delta_i and the diagram's `seed`
  double t_final = 70.0;
  std::string linear_solver = "auto";  // a name solver.linear_solver accepts
  // Log every vessel (like formation.json) or a few columns; unset: every vessel when
  // vessels <= kFullLogMaxVessels.
  std::optional<bool> full_log;
  std::string vessel_subsystem = "subsystems/vessel.json";  // as the diagram references it
};

// Whether the diagram logs every vessel (spec.full_log, or its default for spec.vessels).
bool logs_every_vessel(const FormationSpec& spec);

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

// The diagram. Throws DiagramError for a bad spec (message names the field).
Json formation_diagram(const FormationSpec& spec);

// Writes formation_diagram(spec) to `file` (creating its directory), referencing
// `vessel_json` relative to file's directory (spec.vessel_subsystem is replaced).
// Throws DiagramError if vessel_json does not exist, Error if the file cannot be written.
void write_formation(const FormationSpec& spec, const std::filesystem::path& vessel_json,
                     const std::filesystem::path& file);

// The diagram as text: one line per block, connection, parameter, log column, metric.
std::string format_diagram(const Json& diagram);

}  // namespace flotilla::generators
