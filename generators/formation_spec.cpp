#include "generators/formation_spec.hpp"

#include <cmath>
#include <numbers>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/solver_settings.hpp"

namespace flotilla::generators {

std::string to_string(Topology topology) {
  switch (topology) {
    case Topology::kTree:
      return "tree";
    case Topology::kChain:
      return "chain";
    case Topology::kRing:
      return "ring";
  }
  return "?";
}

std::string to_string(Layout layout) {
  switch (layout) {
    case Layout::kCircle:
      return "circle";
    case Layout::kGrid:
      return "grid";
  }
  return "?";
}

Topology parse_topology(const std::string& name) {
  if (name == "tree") return Topology::kTree;
  if (name == "chain") return Topology::kChain;
  if (name == "ring") return Topology::kRing;
  throw DiagramError("unknown topology '" + name + "' (expected tree, chain or ring)");
}

Layout parse_layout(const std::string& name) {
  if (name == "circle") return Layout::kCircle;
  if (name == "grid") return Layout::kGrid;
  throw DiagramError("unknown layout '" + name + "' (expected circle or grid)");
}

double paper_spacing() {
  return 2.0 * std::sin(std::numbers::pi / 5);
}

void validate_formation_spec(const FormationSpec& spec) {
  if (spec.vessels < 1 || spec.vessels > kMaxVessels)
    throw DiagramError("formation: vessels must be an integer from 1 to " +
                       std::to_string(kMaxVessels) + ", got " + std::to_string(spec.vessels));
  if (spec.topology == Topology::kRing && spec.vessels < 2)
    throw DiagramError("formation: a ring needs at least 2 vessels, got 1");
  if (!(spec.spacing > 0.0) || !std::isfinite(spec.spacing))
    throw DiagramError("formation: spacing must be a positive number, got " +
                       format_number(spec.spacing));
  if (spec.seed > kMaxSeed)
    throw DiagramError("formation: seed must be an integer from 0 to 2^52 = " +
                       std::to_string(kMaxSeed) + ", got " + std::to_string(spec.seed));
  if (!(spec.t_final > 0.0) || !std::isfinite(spec.t_final))
    throw DiagramError("formation: t_final must be a positive number, got " +
                       format_number(spec.t_final));
  parse_linear_solver(spec.linear_solver);  // throws, listing the names it accepts
  if (spec.vessel_subsystem.empty())
    throw DiagramError("formation: the vessel subsystem path is empty");
}

bool logs_every_vessel(const FormationSpec& spec) {
  return spec.full_log.value_or(spec.vessels <= kFullLogMaxVessels);
}

}  // namespace flotilla::generators
