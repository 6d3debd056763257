#include "generators/formation.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/engine/random.hpp"
#include "framework/engine/solver_settings.hpp"

namespace flotilla::generators {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
// The initial offsets are drawn from SplitMix64(seed ^ kDeltaSalt), so that they are not the
// first draws of vessel 1's disturbance, which seeds SplitMix64 with seed itself.
constexpr std::uint64_t kDeltaSalt = 0xD1B54A32D192ED03ULL;
constexpr double kOutputInterval = 0.01;
constexpr double kMetricsWindow = 20.0;  // the "last 20 s" of formation.json's metrics

// ---------------------------------------------------------------------------------------
// The specification.

void validate(const FormationSpec& spec) {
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

// ---------------------------------------------------------------------------------------
// Blocks.

std::string vessel_name(int i) {
  return "vessel" + std::to_string(i);
}

std::string port(const std::string& block, const std::string& name) {
  return block + "." + name;
}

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
// Log, metrics, figures, solver.

const char* const kAxes[] = {"u", "v", "r"};

std::string element(const std::string& signal, int index) {
  return signal + "[" + std::to_string(index) + "]";
}

void log_pose(Json& log, const std::string& suffix, const std::string& signal) {
  log["x" + suffix] = element(signal, 0);
  log["y" + suffix] = element(signal, 1);
  log["psi" + suffix] = element(signal, 2);
}

void log_motion(Json& log, int i) {
  const std::string v = vessel_name(i);
  const std::string s = std::to_string(i);
  log_pose(log, s, port(v, "eta"));
  for (int c = 0; c < 3; ++c) log[kAxes[c] + s] = element(port(v, "nu"), c);
  for (int c = 0; c < 3; ++c)
    log["tau" + s + "_" + kAxes[c]] = element(port(v + "/kinetic_law", "tau"), c);
}

void log_norms(Json& log, int i) {
  const std::string v = vessel_name(i);
  const std::string s = std::to_string(i);
  log["wdot_L2_" + s] = port(v + "/wdot_l2", "norm");
  log["nut_L2_" + s] = port(v + "/nut_l2", "norm");
  log["z2_L2_" + s] = port(v + "/z2_l2", "norm");
  log["tau_L2_" + s] = port(v + "/tau_l2", "norm");
}

void log_formation_errors(Json& log) {
  log["z1norm"] = "z1_norm.y";
  log["eF"] = "metrics.formation_error";
  log["eC"] = "metrics.centroid_error";
}

// Every vessel, in formation.json's columns and order.
Json full_log(int vessels) {
  Json log = Json::object();
  for (int i = 1; i <= vessels; ++i) log_motion(log, i);
  log_formation_errors(log);
  for (int c = 0; c < 3; ++c) log[std::string("f1_") + kAxes[c]] = element("vessel1/kinetics.f", c);
  for (int c = 0; c < 3; ++c)
    log[std::string("fhat1_") + kAxes[c]] = element("vessel1/weights.estimate", c);
  log_pose(log, "0", "leader.eta0");
  for (int i = 1; i <= vessels; ++i) log_norms(log, i);
  for (int c = 0; c < 3; ++c) log[std::string("om1_") + kAxes[c]] = element("vessel1.omega", c);
  for (int c = 0; c < 3; ++c)
    log[std::string("omhat1_") + kAxes[c]] = element("vessel1.omega_used", c);
  return log;
}

// The leader, vessel 1's pose, the formation errors and vessel 1's ||W_hat_dot||_L2.
Json summary_log() {
  Json log = Json::object();
  log_pose(log, "0", "leader.eta0");
  log_pose(log, "1", "vessel1.eta");
  log_formation_errors(log);
  log["wdot_L2_1"] = "vessel1/wdot_l2.norm";
  return log;
}

Json metric(const std::string& op, const std::string& column, const std::string& description) {
  return {{"op", op}, {"column", column}, {"description", description}};
}

Json last_window(Json m) {
  m["last"] = kMetricsWindow;
  return m;
}

Json vessel_labels(int vessels) {
  Json labels = Json::array();
  for (int i = 1; i <= vessels; ++i) labels.push_back("vessel " + std::to_string(i));
  return labels;
}

// One final value per vessel of the column prefix + i.
Json per_vessel_final(const std::string& prefix, int vessels, const std::string& description) {
  Json columns = Json::array();
  for (int i = 1; i <= vessels; ++i) columns.push_back(prefix + std::to_string(i));
  return {{"op", "final"},
          {"columns", columns},
          {"labels", vessel_labels(vessels)},
          {"description", description}};
}

Json per_vessel_tau(const std::string& op, int vessels, const std::string& description) {
  Json columns = Json::array();
  for (int i = 1; i <= vessels; ++i) {
    const std::string s = std::to_string(i);
    columns.push_back({"tau" + s + "_u", "tau" + s + "_v", "tau" + s + "_r"});
  }
  return {{"op", op},
          {"columns", columns},
          {"labels", vessel_labels(vessels)},
          {"description", description}};
}

Json vessel1_axes(const std::string& op, const std::string& a, const std::string& b,
                  const std::string& description) {
  Json columns = Json::array();
  for (const char* axis : kAxes) {
    if (b.empty())
      columns.push_back(a + axis);
    else
      columns.push_back({a + axis, b + axis});
  }
  return {{"op", op},
          {"columns", columns},
          {"last", kMetricsWindow},
          {"labels", {"u", "v", "r"}},
          {"description", description}};
}

void add_tracking_metrics(Json& metrics) {
  metrics["z1_final"] = metric("final", "z1norm", "||z_1(t*)||");
  metrics["eF_final"] = metric("final", "eF", "formation error (4) at t*");
  metrics["eF_max_last20"] =
      last_window(metric("max", "eF", "largest formation error (4) over the last 20 s"));
  metrics["eC_max_last20"] =
      last_window(metric("max", "eC", "largest centroid error (5) over the last 20 s"));
}

// formation.json's metrics, for every vessel.
Json full_metrics(int n) {
  Json metrics = Json::object();
  metrics["wdot_L2"] = per_vessel_final(
      "wdot_L2_", n, "||W_hat_dot_i||_L2 over [0, t*] (Frobenius norm inside the integral)");
  metrics["nut_L2"] = per_vessel_final("nut_L2_", n, "||nu_tilde_i||_L2 over [0, t*]");
  metrics["z2_L2"] = per_vessel_final("z2_L2_", n, "||z_i2||_L2 over [0, t*]");
  metrics["tau_L2"] = per_vessel_final("tau_L2_", n, "||tau_i||_L2 over [0, t*]");
  metrics["tau_peak"] =
      per_vessel_tau("max_abs", n, "peak |tau_i| per axis [u, v, r] on the 0.01 s grid");
  metrics["tau_tv"] = per_vessel_tau("total_variation", n,
                                     "sum_k |tau_i(t_k+1) - tau_i(t_k)|_1 on the 0.01 s grid");
  add_tracking_metrics(metrics);
  metrics["f1_rms_error_last20"] = vessel1_axes(
      "rms_error", "fhat1_", "f1_", "RMS of W_hat^T phi - f for vessel 1 over the last 20 s");
  metrics["f1_rms_last20"] =
      vessel1_axes("rms", "f1_", "", "RMS of the true f of vessel 1 over the last 20 s");
  metrics["om1_rms_error_last20"] = vessel1_axes(
      "rms_error", "omhat1_", "om1_", "RMS of omega_used - omega for vessel 1 over the last 20 s");
  metrics["om1_rms_last20"] =
      vessel1_axes("rms", "om1_", "", "RMS of the true omega of vessel 1 over the last 20 s");
  return metrics;
}

Json summary_metrics() {
  Json metrics = Json::object();
  add_tracking_metrics(metrics);
  metrics["eC_final"] = metric("final", "eC", "centroid error (5) at t*");
  metrics["wdot_L2_1"] = metric("final", "wdot_L2_1", "||W_hat_dot_1||_L2 over [0, t*]");
  return metrics;
}

Json series(const std::string& choice, const std::string& x, const std::string& y,
            const std::string& title) {
  return {{"choice", choice}, {"x", x}, {"y", y}, {"title", title}};
}

// The x-y paths of the leader and every vessel, one panel per choice (the paper's Figure 4).
Json trajectories_figure(int vessels, const std::string& a, const std::string& b) {
  Json panels = Json::array();
  for (const std::string& choice : {a, b}) {
    Json curves = Json::array();
    Json leader = series(choice, "x0", "y0", "leader");
    leader["style"] = "dashed";
    curves.push_back(leader);
    for (int i = 1; i <= vessels; ++i) {
      const std::string s = std::to_string(i);
      curves.push_back(series(choice, "x" + s, "y" + s, "vessel " + s));
    }
    panels.push_back({{"title", choice},
                      {"xlabel", "x [m]"},
                      {"ylabel", "y [m]"},
                      {"aspect", "equal"},
                      {"key", "outside right top"},
                      {"series", curves}});
  }
  return {{"name", "trajectories"},
          {"title", "Formation trajectories in the x-y plane"},
          {"size", {1400, 700}},
          {"layout", {1, 2}},
          {"panels", panels}};
}

Json error_panel(const std::string& column, const std::string& ylabel, const std::string& a,
                 const std::string& b) {
  Json second = series(b, "time", column, b);
  second["style"] = "dashed";
  return {{"title", ylabel},
          {"xlabel", "t [s]"},
          {"ylabel", ylabel},
          {"series", {series(a, "time", column, a), second}}};
}

Json tracking_figure(const std::string& a, const std::string& b) {
  return {{"name", "tracking"},
          {"title", "Surface and formation errors"},
          {"size", {1000, 800}},
          {"layout", {2, 1}},
          {"panels", {error_panel("z1norm", "||z_1||", a, b), error_panel("eF", "e_F [m]", a, b)}}};
}

Json full_figures(int vessels) {
  auto figures_of = [&](const std::string& a, const std::string& b) {
    return Json::array({trajectories_figure(vessels, a, b), tracking_figure(a, b)});
  };
  return {{"adaptation", figures_of("pndsc", "ndsc")},
          {"information", figures_of("velocity", "position")}};
}

Json solver_section(const FormationSpec& spec) {
  return {{"method", "bdf"},
          {"linear_solver", spec.linear_solver},
          {"rtol", 1e-6},
          {"atol", 1e-8},
          {"t_final", spec.t_final},
          {"output_interval", kOutputInterval},
          {"comment", "SCENARIO.md section 7: BDF, rtol 1e-6, atol 1e-8 (" +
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
         " CyberShip II vessels (SCENARIO.md; docs/formations.md): a leader on a circle of "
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
  return 2.0 * std::sin(kPi / 5);
}

bool logs_every_vessel(const FormationSpec& spec) {
  return spec.full_log.value_or(spec.vessels <= kFullLogMaxVessels);
}

std::vector<VesselLinks> communication_graph(int vessels, Topology topology) {
  FormationSpec spec;
  spec.vessels = vessels;
  spec.topology = topology;
  validate(spec);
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
  validate(spec);
  return spec.layout == Layout::kCircle ? circle_offsets(spec.vessels, spec.spacing)
                                        : grid_offsets(spec.vessels, spec.spacing);
}

std::vector<Offset> initial_offsets(const FormationSpec& spec) {
  validate(spec);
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

Json formation_diagram(const FormationSpec& spec) {
  validate(spec);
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

std::string format_diagram(const Json& diagram) {
  std::ostringstream out;
  out << "{";
  const char* separator = "\n";
  for (const auto& [key, value] : diagram.items()) {
    out << separator << "  " << Json(key).dump() << ": ";
    separator = ",\n";
    if (value.is_array() && !value.empty()) {
      out << "[";
      const char* item_separator = "\n";
      for (const Json& item : value) {
        out << item_separator << "    " << item.dump();
        item_separator = ",\n";
      }
      out << "\n  ]";
    } else if (value.is_object() && !value.empty()) {
      out << "{";
      const char* item_separator = "\n";
      for (const auto& [name, item] : value.items()) {
        out << item_separator << "    " << Json(name).dump() << ": " << item.dump();
        item_separator = ",\n";
      }
      out << "\n  }";
    } else {
      out << value.dump();
    }
  }
  out << "\n}\n";
  return out.str();
}

namespace {

// The vessel subsystem's path as a file in `directory` refers to it.
std::string relative_reference(const fs::path& target, const fs::path& directory) {
  const fs::path from = fs::absolute(directory.empty() ? fs::path(".") : directory);
  const fs::path relative = fs::relative(fs::absolute(target), from);
  return (relative.empty() ? fs::absolute(target) : relative).generic_string();
}

}  // namespace

void write_formation(const FormationSpec& spec, const fs::path& vessel_json, const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(vessel_json, ec))
    throw DiagramError("formation: the vessel subsystem file '" + vessel_json.string() +
                       "' does not exist");
  FormationSpec located = spec;
  located.vessel_subsystem = relative_reference(vessel_json, file.parent_path());
  const std::string text = format_diagram(formation_diagram(located));
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error("formation: cannot write '" + file.string() + "'");
}

}  // namespace flotilla::generators
