#include "generators/formation_graph.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "framework/engine/random.hpp"

namespace flotilla::generators {

namespace {

constexpr double kPi = std::numbers::pi;
// The initial offsets are drawn from SplitMix64(seed ^ kDeltaSalt), so that they are not the
// first draws of vessel 1's disturbance, which seeds SplitMix64 with seed itself.
constexpr std::uint64_t kDeltaSalt = 0xD1B54A32D192ED03ULL;

// ---------------------------------------------------------------------------------------
// Communication graphs.

// The tree's vessels in breadth-first order: vessel 2 (the leader's), 1, 3, 4, ..., N.
int vessel_in_breadth_first_order(int position, int vessels) {
  if (vessels == 1) return 1;
  if (position == 0) return 2;
  if (position == 1) return 1;
  return position + 1;
}

// Breadth-first positions p + 1 = 2^l + o (level l, offset o < 2^l): the nodes of level l
// are dealt in turn to the nodes of level l - 1, so node o's parent is node o mod 2^(l-1)
// of the level above (the binary number p + 1 without its second-highest bit).
int tree_parent_position(int position) {
  const int label = position + 1;
  int level_size = 1;
  while (level_size * 2 <= label) level_size *= 2;
  const int half = level_size / 2;
  return half + (label - level_size) % half - 1;
}

std::vector<VesselLinks> tree_graph(int vessels) {
  std::vector<VesselLinks> graph(vessels);
  graph[vessel_in_breadth_first_order(0, vessels) - 1].receives_leader = true;
  for (int p = 1; p < vessels; ++p)
    graph[vessel_in_breadth_first_order(p, vessels) - 1].neighbor =
        vessel_in_breadth_first_order(tree_parent_position(p), vessels);
  return graph;
}

std::vector<VesselLinks> chain_graph(int vessels) {
  std::vector<VesselLinks> graph(vessels);
  graph[0].receives_leader = true;
  for (int i = 2; i <= vessels; ++i) graph[i - 1].neighbor = i - 1;
  return graph;
}

std::vector<VesselLinks> ring_graph(int vessels) {
  std::vector<VesselLinks> graph = chain_graph(vessels);
  graph[0].neighbor = vessels;
  return graph;
}

// ---------------------------------------------------------------------------------------
// Layouts.

// Vessel i's slot on the unit circle: vessel 1 at angle pi, then pairs on either side,
// 2k and 2k + 1 at pi -+ 2 pi k / N. The angle is reduced to [0, pi/2] and computed as
// (m pi) / N, so that five vessels give the paper's P_i bit for bit.
Offset circle_slot(int vessel, int vessels) {
  const int m = 2 * (vessel / 2);  // the angle from vessel 1's slot, in units of pi / N
  const double side = vessel % 2 == 0 ? 1.0 : -1.0;
  double x = 0.0;
  double y_magnitude = 0.0;
  if (2 * m <= vessels) {
    x = -std::cos(m * kPi / vessels);
    y_magnitude = std::sin(m * kPi / vessels);
  } else {
    x = std::cos((vessels - m) * kPi / vessels);
    y_magnitude = std::sin((vessels - m) * kPi / vessels);
  }
  return {x, y_magnitude == 0.0 ? 0.0 : side * y_magnitude, 0.0};
}

std::vector<Offset> circle_offsets(int vessels, double spacing) {
  if (vessels == 1) return {{0.0, 0.0, 0.0}};  // on the leader
  // The chord between neighbouring slots of a circle of radius r is 2 r sin(pi / N).
  const double radius = spacing / (2.0 * std::sin(kPi / vessels));
  std::vector<Offset> offsets;
  for (int i = 1; i <= vessels; ++i) {
    const Offset unit = circle_slot(i, vessels);
    offsets.push_back({radius * unit[0], radius * unit[1], 0.0});
  }
  return offsets;
}

int grid_columns(int vessels) {
  int columns = 1;
  while (columns * columns < vessels) ++columns;
  return columns;
}

// Row by row from the top left, vessel 1 first; the grid's centre is the leader.
std::vector<Offset> grid_offsets(int vessels, double spacing) {
  const int columns = grid_columns(vessels);
  const int rows = (vessels + columns - 1) / columns;
  std::vector<Offset> offsets;
  for (int j = 0; j < vessels; ++j) {
    const double x = (j % columns - (columns - 1) / 2.0) * spacing;
    const double y = ((rows - 1) / 2.0 - j / columns) * spacing;
    offsets.push_back({x == 0.0 ? 0.0 : x, y == 0.0 ? 0.0 : y, 0.0});
  }
  return offsets;
}

}  // namespace

std::vector<VesselLinks> communication_graph(int vessels, Topology topology) {
  FormationSpec spec;
  spec.vessels = vessels;
  spec.topology = topology;
  validate_formation_spec(spec);
  switch (topology) {
    case Topology::kTree:
      return tree_graph(vessels);
    case Topology::kChain:
      return chain_graph(vessels);
    case Topology::kRing:
      return ring_graph(vessels);
  }
  return {};
}

std::vector<Offset> formation_offsets(const FormationSpec& spec) {
  validate_formation_spec(spec);
  return spec.layout == Layout::kCircle ? circle_offsets(spec.vessels, spec.spacing)
                                        : grid_offsets(spec.vessels, spec.spacing);
}

std::vector<Offset> initial_offsets(const FormationSpec& spec) {
  validate_formation_spec(spec);
  const std::uint64_t stream = spec.seed ^ kDeltaSalt;
  const double range[3] = {kDeltaPositionRange, kDeltaPositionRange, kDeltaHeadingRange};
  std::vector<Offset> deltas(spec.vessels);
  for (int i = 0; i < spec.vessels; ++i)
    for (int c = 0; c < 3; ++c) {
      const double u = uniform_at(stream, 3 * static_cast<std::uint64_t>(i) + c);  // (0, 1]
      deltas[i][c] = (2.0 * u - 1.0) * range[c];
    }
  return deltas;
}

}  // namespace flotilla::generators
