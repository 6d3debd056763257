#include "generators/formation.hpp"

#include <system_error>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "generators/diagram_file.hpp"
#include "generators/formation_log.hpp"
#include "generators/formation_names.hpp"

namespace flotilla::generators {

namespace fs = std::filesystem;

namespace {

constexpr double kOutputInterval = 0.01;

// ---------------------------------------------------------------------------------------
// Blocks.

Json vector_json(const Offset& v) {
  return Json::array({v[0], v[1], v[2]});
}

Json vessel_block(int i, const VesselLinks& links, const std::vector<Offset>& offsets,
                  const Offset& delta, const std::string& subsystem) {
  const Offset& p = offsets[i - 1];
  Json params = Json::object();
  params["index"] = i;
  params["seed"] = "=seed";
  params["P"] = vector_json(p);
  params["eta_initial"] = vector_json({p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]});
  params["a0"] = links.receives_leader ? 1 : 0;
  if (links.neighbor > 0) {
    params["a_neighbor"] = 1;
    params["P_neighbor"] = vector_json(offsets[links.neighbor - 1]);
  }
  params["a_d"] = links.in_degree();
  Json block = {{"name", vessel_name(i)}, {"subsystem", subsystem}, {"params", params}};
  if (links.neighbor == 0) block["variants"] = {{"neighbors", "none"}};
  return block;
}

Json mux_block(const std::string& name, int vessels) {
  return {{"name", name}, {"type", "Mux"}, {"params", {{"widths", std::vector<int>(vessels, 3)}}}};
}

Json offsets_matrix(const std::vector<Offset>& offsets) {
  Json rows = Json::array();
  for (const Offset& p : offsets) rows.push_back(vector_json(p));
  return rows;
}

Json blocks_section(const FormationSpec& spec, const std::vector<VesselLinks>& graph,
                    const std::vector<Offset>& offsets) {
  const int n = spec.vessels;
  const std::vector<Offset> deltas = initial_offsets(spec);
  Json blocks = Json::array();
  blocks.push_back({{"name", "leader"},
                    {"type", "LeaderTrajectory"},
                    {"params", {{"radius", "=leader_radius"}, {"rate", "=leader_rate"}}}});
  for (int i = 1; i <= n; ++i)
    blocks.push_back(vessel_block(i, graph[i - 1], offsets, deltas[i - 1], spec.vessel_subsystem));
  blocks.push_back(mux_block("z1_all", n));
  blocks.push_back({{"name", "z1_norm"},
                    {"type", "Norm"},
                    {"params", {{"width", 3 * n}}},
                    {"comment", "||z_1|| = sqrt(sum_i ||z_i1||^2), Figure 5(c)"}});
  blocks.push_back(mux_block("eta_all", n));
  blocks.push_back({{"name", "metrics"},
                    {"type", "FormationMetrics"},
                    {"params", {{"offsets", offsets_matrix(offsets)}}},
                    {"comment", "e_F (4) and e_C (5)"}});
  return blocks;
}

// ---------------------------------------------------------------------------------------
// Connections.

Json connection(const std::string& from, Json to) {
  return {{"from", from}, {"to", std::move(to)}};
}

Json leader_connections(int vessels) {
  Json to_eta0 = Json::array();
  Json to_eta0_dot = Json::array();
  for (int i = 1; i <= vessels; ++i) {
    to_eta0.push_back(port(vessel_name(i), "eta0"));
    to_eta0_dot.push_back(port(vessel_name(i), "eta0_dot"));
  }
  to_eta0.push_back("metrics.eta0");
  return Json::array(
      {connection("leader.eta0", to_eta0), connection("leader.eta0_dot", to_eta0_dot)});
}

void add_neighbor_connections(int i, int j, Json& connections) {
  Json eta = connection(port(vessel_name(j), "eta"), port(vessel_name(i), "neighbor_eta"));
  eta["comment"] = "a_" + std::to_string(i) + "," + std::to_string(j) + " = 1";
  connections.push_back(std::move(eta));
  connections.push_back(
      connection(port(vessel_name(j), "nu"), port(vessel_name(i), "neighbor_nu")));
}

Json connections_section(const std::vector<VesselLinks>& graph) {
  const int n = static_cast<int>(graph.size());
  Json connections = leader_connections(n);
  for (int i = 1; i <= n; ++i)
    if (graph[i - 1].neighbor > 0) add_neighbor_connections(i, graph[i - 1].neighbor, connections);
  for (int i = 1; i <= n; ++i) {
    const std::string u = "u" + std::to_string(i);
    connections.push_back(connection(port(vessel_name(i), "z1"), port("z1_all", u)));
    connections.push_back(connection(port(vessel_name(i), "eta"), port("eta_all", u)));
  }
  connections.push_back(connection("z1_all.y", "z1_norm.u"));
  connections.push_back(connection("eta_all.y", "metrics.eta"));
  return connections;
}

// ---------------------------------------------------------------------------------------
// Solver, name and description; where the vessel subsystem is.

Json solver_section(const FormationSpec& spec) {
  return {{"method", "bdf"},
          {"linear_solver", spec.linear_solver},
          {"rtol", 1e-6},
          {"atol", 1e-8},
          {"t_final", spec.t_final},
          {"output_interval", kOutputInterval},
          {"comment", "docs/scenario.md section 8: BDF, rtol 1e-6, atol 1e-8 (" +
                          std::to_string(spec.vessels) + " vessels)"}};
}

std::string command_line(const FormationSpec& spec) {
  std::string text = "flotilla formation --vessels " + std::to_string(spec.vessels) +
                     " --topology " + to_string(spec.topology) + " --layout " +
                     to_string(spec.layout) + " --spacing " + format_number(spec.spacing) +
                     " --seed " + std::to_string(spec.seed) + " --t-final " +
                     format_number(spec.t_final) + " --linear-solver " + spec.linear_solver;
  return text + (logs_every_vessel(spec) ? " --full-log" : " --summary-log");
}

std::string description(const FormationSpec& spec) {
  return "Distributed formation tracking of " + std::to_string(spec.vessels) +
         " CyberShip II vessels (docs/scenario.md; docs/formations.md): a leader on a circle of "
         "radius 4 m, a " +
         to_string(spec.topology) + " communication graph, formation offsets on a " +
         to_string(spec.layout) + ", initial offsets from seed " + std::to_string(spec.seed) +
         ". Generated by: " + command_line(spec);
}

std::string diagram_name(const FormationSpec& spec) {
  return "formation_" + to_string(spec.topology) + "_" + to_string(spec.layout) + "_" +
         std::to_string(spec.vessels);
}

}  // namespace

// ---------------------------------------------------------------------------------------

Json formation_diagram(const FormationSpec& spec) {
  validate_formation_spec(spec);
  const std::vector<VesselLinks> graph = communication_graph(spec.vessels, spec.topology);
  const std::vector<Offset> offsets = formation_offsets(spec);
  const bool full = logs_every_vessel(spec);
  Json d = Json::object();
  d["name"] = diagram_name(spec);
  d["description"] = description(spec);
  d["parameters"] = {{"seed", spec.seed}, {"leader_radius", 4}, {"leader_rate", 0.1}};
  d["blocks"] = blocks_section(spec, graph, offsets);
  d["connections"] = connections_section(graph);
  d["log"] = full ? full_log(spec.vessels) : summary_log();
  d["solver"] = solver_section(spec);
  d["metrics"] = full ? full_metrics(spec.vessels) : summary_metrics();
  if (full) d["figures"] = full_figures(spec.vessels);
  return d;
}

void write_formation(const FormationSpec& spec, const fs::path& vessel_json, const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(vessel_json, ec))
    throw DiagramError("formation: the vessel subsystem file '" + vessel_json.string() +
                       "' does not exist");
  FormationSpec located = spec;
  located.vessel_subsystem = relative_reference(vessel_json, file.parent_path());
  write_diagram_text(format_diagram(formation_diagram(located)), file, "formation");
}

}  // namespace flotilla::generators
