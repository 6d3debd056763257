#pragma once
// What a formation diagram is asked to be (docs/formations.md): the number of vessels, the
// communication graph's topology, the layout of the offsets, the seed, the solver's settings
// and the log's detail; the names of the topologies and layouts, and the checks of a spec.
#include <cstdint>
#include <optional>
#include <string>

namespace flotilla::generators {

enum class Topology { kTree, kChain, kRing };
enum class Layout { kCircle, kGrid };

std::string to_string(Topology topology);
std::string to_string(Layout layout);
Topology parse_topology(const std::string& name);  // throws DiagramError
Layout parse_layout(const std::string& name);      // throws DiagramError

// The distance between neighbouring slots of docs/scenario.md's five-vessel circle of radius 1,
// 2 sin(pi/5): with it, a circle of five vessels is the paper's.
double paper_spacing();

inline constexpr int kMaxVessels = 100000;
inline constexpr int kFullLogMaxVessels = 20;          // the default log detail's threshold
inline constexpr std::uint64_t kMaxSeed = 1ULL << 52;  // seed + index - 1 stays exact in a double
inline constexpr double kDeltaPositionRange = 0.6;     // |dx|, |dy| <= 0.6 (docs/scenario.md)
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

// Throws DiagramError for a bad spec, naming the first bad field and its value.
void validate_formation_spec(const FormationSpec& spec);

// Whether the diagram logs every vessel (spec.full_log, or its default for spec.vessels).
bool logs_every_vessel(const FormationSpec& spec);

}  // namespace flotilla::generators
