// The formation generator (generators/formation.hpp, docs/formations.md) and the command
// `flotilla formation`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <set>

#include "framework/engine/error.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "generators/formation.hpp"
#include "tests/support/diagram_json.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::generators::formation_generator_test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr int kStatesPerVessel = 103;  // 515 / 5 for diagrams/paper/formation.json

std::string paper_formation() {
  return test::source_dir() + "/diagrams/paper/formation.json";
}

fs::path vessel_json() {
  return fs::path(test::source_dir()) / "diagrams/paper/subsystems/vessel.json";
}

FormationSpec spec_of(int vessels, Topology topology = Topology::kTree,
                      Layout layout = Layout::kCircle) {
  FormationSpec spec;
  spec.vessels = vessels;
  spec.topology = topology;
  spec.layout = layout;
  return spec;
}

using test::block_named;  // tests/support/diagram_json.hpp

// The source connected to `input` ("vessel1.neighbor_eta"), or "" if none.
std::string driver_of(const Json& diagram, const std::string& input) {
  for (const Json& c : diagram["connections"]) {
    const Json& to = c["to"];
    if (to.is_string() ? to == input : std::find(to.begin(), to.end(), input) != to.end())
      return c["from"].get<std::string>();
  }
  return "";
}

std::string vessel(int i) {
  return "vessel" + std::to_string(i);
}

double distance(const Offset& a, const Offset& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double nearest_distance(const std::vector<Offset>& points, std::size_t i) {
  double nearest = INFINITY;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (j != i) nearest = std::min(nearest, distance(points[i], points[j]));
  return nearest;
}

std::string written(const FormationSpec& spec, const std::string& name) {
  const std::string file = test::temp_dir("formation_" + name) + "/" + name + ".json";
  write_formation(spec, vessel_json(), file);
  return file;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------------------------------
// Communication graphs.

TEST(FormationGenerator, TreeOfFiveIsScenarioGraph) {
  // docs/scenario.md section 3: leader -> 2, 2 -> 1, 2 -> 3, 1 -> 4, 3 -> 5.
  const std::vector<VesselLinks> graph = communication_graph(5, Topology::kTree);
  const int neighbor[] = {2, 0, 2, 1, 3};
  const bool leader[] = {false, true, false, false, false};
  ASSERT_EQ(graph.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(graph[i].neighbor, neighbor[i]) << "vessel " << i + 1;
    EXPECT_EQ(graph[i].receives_leader, leader[i]) << "vessel " << i + 1;
    EXPECT_EQ(graph[i].in_degree(), 1) << "vessel " << i + 1;
  }
}

TEST(FormationGenerator, TreeOfFiveIsWiredLikeThePapersDiagram) {
  const Json generated = formation_diagram(spec_of(5));
  const Json paper = Json::parse(test::read_file(paper_formation()));
  for (int i = 1; i <= 5; ++i) {
    const Json& g = block_named(generated, vessel(i));
    const Json& p = block_named(paper, vessel(i));
    EXPECT_EQ(g["params"]["index"], i);
    EXPECT_EQ(g["params"]["a0"], p["params"]["a0"]) << vessel(i);
    EXPECT_EQ(g["params"]["a_d"], p["params"]["a_d"]) << vessel(i);
    EXPECT_EQ(g.value("variants", Json()), p.value("variants", Json())) << vessel(i);
    for (const char* input : {".neighbor_eta", ".neighbor_nu", ".eta0", ".eta0_dot"})
      EXPECT_EQ(driver_of(generated, vessel(i) + input), driver_of(paper, vessel(i) + input))
          << vessel(i) << input;
  }
  EXPECT_EQ(driver_of(generated, "vessel1.neighbor_eta"), "vessel2.eta");
  EXPECT_EQ(driver_of(generated, "vessel4.neighbor_nu"), "vessel1.nu");
  EXPECT_EQ(driver_of(generated, "vessel5.neighbor_eta"), "vessel3.eta");
  EXPECT_EQ(driver_of(generated, "vessel2.neighbor_eta"), "");
  EXPECT_EQ(block_named(generated, "vessel2")["params"]["a0"], 1);
}

TEST(FormationGenerator, LargerTreeIsABinarySpanningTreeDealtLevelByLevel) {
  const int n = 1000;
  const std::vector<VesselLinks> graph = communication_graph(n, Topology::kTree);
  std::vector<int> children(n + 1, 0);
  int leader_links = 0;
  int deepest = 0;
  for (int i = 1; i <= n; ++i) {
    const VesselLinks& links = graph[i - 1];
    EXPECT_EQ(links.in_degree(), 1) << "vessel " << i;
    leader_links += links.receives_leader ? 1 : 0;
    ++children[links.neighbor];
    int depth = 1;  // hops from the leader
    for (int j = i; graph[j - 1].neighbor > 0 && depth <= n; j = graph[j - 1].neighbor) ++depth;
    deepest = std::max(deepest, depth);
  }
  EXPECT_EQ(leader_links, 1);
  EXPECT_TRUE(graph[1].receives_leader);
  EXPECT_LE(*std::max_element(children.begin() + 1, children.end()), 2);
  EXPECT_EQ(deepest, 10);  // floor(log2(1000)) + 1: every vessel reaches the leader
  // The third level (vessels 4 to 7) is dealt to vessels 1 and 3 in turn, the fourth
  // (8 to 15) to vessels 4, 5, 6, 7 in turn.
  const int expected[][2] = {{6, 1}, {7, 3}, {8, 4}, {9, 5}, {11, 7}, {12, 4}, {15, 7}, {16, 8}};
  for (const auto& [child, parent] : expected)
    EXPECT_EQ(graph[child - 1].neighbor, parent) << "vessel " << child;
}

TEST(FormationGenerator, ChainOfSixPassesTheLeaderDownTheLine) {
  const std::vector<VesselLinks> graph = communication_graph(6, Topology::kChain);
  const Json d = formation_diagram(spec_of(6, Topology::kChain));
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(graph[i - 1].neighbor, i - 1) << "vessel " << i;
    EXPECT_EQ(graph[i - 1].receives_leader, i == 1) << "vessel " << i;
    const Json& params = block_named(d, vessel(i))["params"];
    EXPECT_EQ(params["a_d"], 1) << vessel(i);
    EXPECT_EQ(params["a0"], i == 1 ? 1 : 0) << vessel(i);
    EXPECT_EQ(driver_of(d, vessel(i) + ".neighbor_eta"), i == 1 ? "" : vessel(i - 1) + ".eta");
  }
  EXPECT_EQ(block_named(d, "vessel1")["variants"]["neighbors"], "none");
  EXPECT_FALSE(block_named(d, "vessel2").contains("variants"));
  EXPECT_EQ(driver_of(d, "vessel6.neighbor_nu"), "vessel5.nu");
}

TEST(FormationGenerator, RingOfSixClosesOnVesselOneWhichAlsoHearsTheLeader) {
  const std::vector<VesselLinks> graph = communication_graph(6, Topology::kRing);
  FormationSpec spec = spec_of(6, Topology::kRing);
  const Json d = formation_diagram(spec);
  const std::vector<Offset> p = formation_offsets(spec);
  const int neighbor[] = {6, 1, 2, 3, 4, 5};
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(graph[i - 1].neighbor, neighbor[i - 1]) << "vessel " << i;
    EXPECT_EQ(graph[i - 1].receives_leader, i == 1);
    const Json& block = block_named(d, vessel(i));
    EXPECT_EQ(block["params"]["a_d"], i == 1 ? 2 : 1) << vessel(i);
    EXPECT_EQ(block["params"]["a0"], i == 1 ? 1 : 0) << vessel(i);
    EXPECT_EQ(block["params"]["a_neighbor"], 1) << vessel(i);
    EXPECT_FALSE(block.contains("variants")) << vessel(i);
    EXPECT_EQ(block["params"]["P_neighbor"][0].get<double>(), p[neighbor[i - 1] - 1][0]);
    EXPECT_EQ(driver_of(d, vessel(i) + ".neighbor_eta"), vessel(neighbor[i - 1]) + ".eta");
    EXPECT_EQ(driver_of(d, vessel(i) + ".neighbor_nu"), vessel(neighbor[i - 1]) + ".nu");
  }
}

TEST(FormationGenerator, BadSpecificationsAreRejectedWithTheirValue) {
  EXPECT_NE(error_of([] { formation_diagram(spec_of(0)); }).find("vessels must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of([] { communication_graph(1, Topology::kRing); }).find("at least 2 vessels"),
            std::string::npos);
  FormationSpec spec;
  spec.spacing = -1.0;
  EXPECT_NE(error_of([&] { formation_diagram(spec); }).find("spacing must be a positive number"),
            std::string::npos);
  spec = FormationSpec{};
  spec.linear_solver = "lu";
  EXPECT_NE(error_of([&] { formation_diagram(spec); }).find("unknown linear solver 'lu'"),
            std::string::npos);
  spec = FormationSpec{};
  spec.t_final = 0.0;
  EXPECT_NE(error_of([&] { formation_diagram(spec); }).find("t_final"), std::string::npos);
  spec = FormationSpec{};
  spec.seed = kMaxSeed + 1;
  EXPECT_NE(error_of([&] { formation_diagram(spec); }).find("seed must be"), std::string::npos);
  EXPECT_NE(error_of([] { parse_topology("star"); }).find("unknown topology 'star'"),
            std::string::npos);
  EXPECT_EQ(parse_layout("grid"), Layout::kGrid);
  EXPECT_NE(error_of([&] {
              write_formation(FormationSpec{}, "no/such/vessel.json", "x.json");
            }).find("'no/such/vessel.json' does not exist"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Formation offsets.

TEST(FormationGenerator, CircleOfFiveIsThePapersFormation) {
  const std::vector<Offset> p = formation_offsets(FormationSpec{});
  // docs/scenario.md section 4, evaluated by the loader from formation.json's expressions: the
  // same numbers bit for bit (both are the same libm calls on the same angles).
  const LoadedDiagram paper = load_diagram(paper_formation());
  ASSERT_EQ(p.size(), 5u);
  for (int i = 1; i <= 5; ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(p[i - 1][c], paper.parameters["P" + std::to_string(i)][c].get<double>())
          << "P" << i << "[" << c << "]";
  EXPECT_EQ(p[0][0], -1.0);
  EXPECT_EQ(p[0][1], 0.0);
  EXPECT_DOUBLE_EQ(p[1][0], -std::cos(2 * kPi / 5));
  EXPECT_DOUBLE_EQ(p[1][1], std::sin(2 * kPi / 5));
  EXPECT_DOUBLE_EQ(p[4][0], std::cos(kPi / 5));
  EXPECT_DOUBLE_EQ(p[4][1], -std::sin(kPi / 5));
  // The diagram carries them: the instances' P and P_neighbor, the metrics' offsets.
  const Json d = formation_diagram(FormationSpec{});
  EXPECT_EQ(block_named(d, "vessel4")["params"]["P"][1].get<double>(), p[3][1]);
  EXPECT_EQ(block_named(d, "vessel4")["params"]["P_neighbor"][0].get<double>(), p[0][0]);
  EXPECT_EQ(block_named(d, "metrics")["params"]["offsets"][2][1].get<double>(), p[2][1]);
}

TEST(FormationGenerator, CircleSlotsAreSpacingApartAroundTheLeader) {
  FormationSpec spec = spec_of(12);
  spec.spacing = 2.5;
  const std::vector<Offset> p = formation_offsets(spec);
  const double radius = 2.5 / (2.0 * std::sin(kPi / 12));
  double cx = 0.0;
  double cy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(std::hypot(p[i][0], p[i][1]), radius, 1e-12) << "vessel " << i + 1;
    EXPECT_NEAR(nearest_distance(p, i), 2.5, 1e-12) << "vessel " << i + 1;
    EXPECT_EQ(p[i][2], 0.0);
    cx += p[i][0];
    cy += p[i][1];
  }
  EXPECT_NEAR(cx, 0.0, 1e-12);
  EXPECT_NEAR(cy, 0.0, 1e-12);
  EXPECT_NEAR(p[0][0], -radius, 1e-12);           // vessel 1 behind the leader
  EXPECT_NEAR(p[11][0], radius, 1e-12);           // vessel 12 opposite
  EXPECT_NEAR(distance(p[0], p[1]), 2.5, 1e-12);  // 2 and 3 either side of 1
  EXPECT_NEAR(distance(p[0], p[2]), 2.5, 1e-12);
  EXPECT_NEAR(p[1][1], -p[2][1], 1e-12);
}

TEST(FormationGenerator, GridRowsOfCeilSqrtNColumnsCentredOnTheLeader) {
  FormationSpec spec = spec_of(10, Topology::kTree, Layout::kGrid);
  spec.spacing = 1.5;
  const std::vector<Offset> p = formation_offsets(spec);  // 4 columns, 3 rows
  ASSERT_EQ(p.size(), 10u);
  EXPECT_DOUBLE_EQ(p[0][0], -2.25);
  EXPECT_DOUBLE_EQ(p[0][1], 1.5);
  EXPECT_DOUBLE_EQ(p[3][0], 2.25);
  EXPECT_DOUBLE_EQ(p[4][1], 0.0);
  EXPECT_DOUBLE_EQ(p[9][0], -0.75);
  EXPECT_DOUBLE_EQ(p[9][1], -1.5);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_DOUBLE_EQ(nearest_distance(p, i), 1.5) << "vessel " << i + 1;
  spec.vessels = 9;  // 3 x 3: vessel 5 in the middle, on the leader
  const std::vector<Offset> square = formation_offsets(spec);
  EXPECT_EQ(square[4], (Offset{0.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(distance(square[0], square[8]), 1.5 * 2 * std::sqrt(2.0));
}

// ---------------------------------------------------------------------------------------
// Initial offsets.

TEST(FormationGenerator, InitialOffsetsAreReproducibleWithinThePapersRange) {
  FormationSpec spec = spec_of(1000);
  const std::vector<Offset> a = initial_offsets(spec);
  EXPECT_EQ(a, initial_offsets(spec));
  spec.topology = Topology::kRing;  // graph and layout do not change them
  spec.layout = Layout::kGrid;
  EXPECT_EQ(a, initial_offsets(spec));
  spec.seed = 2;
  const std::vector<Offset> b = initial_offsets(spec);
  int equal = 0;
  for (std::size_t i = 0; i < a.size(); ++i) equal += a[i] == b[i] ? 1 : 0;
  EXPECT_EQ(equal, 0);
  const double range[] = {0.6, 0.6, 0.3};
  for (int c = 0; c < 3; ++c) {
    double largest = 0.0;
    double mean = 0.0;
    for (const Offset& d : a) {
      EXPECT_LE(std::fabs(d[c]), range[c]);
      largest = std::max(largest, std::fabs(d[c]));
      mean += d[c] / static_cast<double>(a.size());
    }
    EXPECT_GT(largest, 0.95 * range[c]) << c;  // spread over the range
    EXPECT_LT(std::fabs(mean), 0.1 * range[c]) << c;
  }
}

TEST(FormationGenerator, EtaInitialIsOffsetPlusDelta) {
  const FormationSpec spec = spec_of(7, Topology::kChain, Layout::kGrid);
  const Json d = formation_diagram(spec);
  const std::vector<Offset> p = formation_offsets(spec);
  const std::vector<Offset> delta = initial_offsets(spec);
  for (int i = 1; i <= 7; ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(block_named(d, vessel(i))["params"]["eta_initial"][c].get<double>(),
                p[i - 1][c] + delta[i - 1][c]);
  EXPECT_EQ(d["parameters"]["seed"], 1);
  EXPECT_EQ(block_named(d, "vessel7")["params"]["seed"], "=seed");
}

// ---------------------------------------------------------------------------------------
// Log, metrics, solver.

TEST(FormationGenerator, SmallFormationsLogEveryVesselLargeOnesASummary) {
  const Json small = formation_diagram(spec_of(5));
  for (const char* column : {"x5", "tau5_r", "wdot_L2_5", "tau_L2_3", "eF", "z1norm", "fhat1_u"})
    EXPECT_TRUE(small["log"].contains(column)) << column;
  EXPECT_EQ(small["log"]["tau3_v"], "vessel3/kinetic_law.tau[1]");
  EXPECT_EQ(small["metrics"]["wdot_L2"]["columns"].size(), 5u);
  EXPECT_EQ(small["figures"]["adaptation"][0]["panels"][0]["series"].size(), 6u);

  const Json large = formation_diagram(spec_of(kFullLogMaxVessels + 1));
  std::vector<std::string> columns;
  for (const auto& [name, reference] : large["log"].items()) columns.push_back(name);
  EXPECT_EQ(columns, (std::vector<std::string>{"x0", "y0", "psi0", "x1", "y1", "psi1", "z1norm",
                                               "eF", "eC", "wdot_L2_1"}));
  EXPECT_EQ(large["log"]["eF"], "metrics.formation_error");
  EXPECT_TRUE(large["metrics"].contains("eF_final"));
  EXPECT_EQ(large["metrics"]["wdot_L2_1"]["column"], "wdot_L2_1");
  EXPECT_FALSE(large.contains("figures"));

  FormationSpec forced = spec_of(kFullLogMaxVessels + 1);
  forced.full_log = true;
  EXPECT_TRUE(formation_diagram(forced)["log"].contains("tau21_u"));
  forced = spec_of(3);
  forced.full_log = false;
  EXPECT_FALSE(formation_diagram(forced)["log"].contains("x3"));
}

TEST(FormationGenerator, SolverSectionFollowsTheSpecification) {
  FormationSpec spec = spec_of(5);
  spec.t_final = 12.5;
  spec.linear_solver = "krylov";
  const Json solver = formation_diagram(spec)["solver"];
  EXPECT_EQ(solver["method"], "bdf");
  EXPECT_EQ(solver["rtol"], 1e-6);
  EXPECT_EQ(solver["atol"], 1e-8);
  EXPECT_EQ(solver["t_final"], 12.5);
  EXPECT_EQ(solver["linear_solver"], "krylov");
}

// ---------------------------------------------------------------------------------------
// Generated files load, build and run.

TEST(FormationGenerator, GeneratedFilesLoadAndBuildWithStatesPerVesselTimesN) {
  EXPECT_EQ(load_diagram(paper_formation()).system.state_size(), 5 * kStatesPerVessel);
  for (const int n : {5, 50}) {
    const std::string file = written(spec_of(n), "load_" + std::to_string(n));
    const LoadedDiagram d = load_diagram(file);
    EXPECT_EQ(d.system.state_size(), n * kStatesPerVessel) << n;
    EXPECT_EQ(d.name, "formation_tree_circle_" + std::to_string(n));
    // The subsystem is referenced relative to the file.
    const Json text = Json::parse(test::read_file(file));
    const fs::path reference = block_named(text, "vessel1")["subsystem"].get<std::string>();
    EXPECT_TRUE(reference.is_relative()) << reference;
    EXPECT_TRUE(fs::equivalent(fs::path(file).parent_path() / reference, vessel_json()));
  }
  const LoadedDiagram ring =
      load_diagram(written(spec_of(6, Topology::kRing, Layout::kGrid), "ring"));
  EXPECT_EQ(ring.system.state_size(), 6 * kStatesPerVessel);
}

TEST(FormationGenerator, ShortRunOfFiveStartsFromTheOffsetsAndCompletes) {
  FormationSpec spec = spec_of(5);
  spec.t_final = 0.5;
  spec.linear_solver = "krylov";
  const LoadedDiagram d = load_diagram(written(spec, "short_run"));
  Simulator sim(d.system, d.solver);
  MemorySink sink;
  const RunResult result = sim.run(resolve_log(d.system, d.log), sink);
  ASSERT_EQ(result.status, RunResult::Status::kCompleted) << result.message;
  EXPECT_EQ(sink.times().size(), 51u);
  EXPECT_DOUBLE_EQ(sink.times().back(), 0.5);

  // At t = 0: eta_i - P_i = delta_i, eta_0 = 0.
  const std::vector<Offset> p = formation_offsets(spec);
  const std::vector<Offset> delta = initial_offsets(spec);
  const std::vector<VesselLinks> graph = communication_graph(5, Topology::kTree);
  double formation_error = 0.0;
  double z1_squared = 0.0;
  Offset mean{0.0, 0.0, 0.0};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j)
      formation_error = std::max(formation_error, distance(delta[i], delta[j]));
    // ||z_i1|| = ||sum_j a_ij (q_i - q_j) + a_i0 q_i||, q_i = delta_i (R_i is a rotation).
    Offset z{0.0, 0.0, 0.0};
    for (int c = 0; c < 3; ++c) {
      if (graph[i].neighbor > 0) z[c] += delta[i][c] - delta[graph[i].neighbor - 1][c];
      if (graph[i].receives_leader) z[c] += delta[i][c];
      mean[c] += (p[i][c] + delta[i][c]) / 5.0;
    }
    z1_squared += z[0] * z[0] + z[1] * z[1] + z[2] * z[2];
  }
  EXPECT_NEAR(sink.column("eF")[0], formation_error, 1e-12);
  EXPECT_NEAR(sink.column("z1norm")[0], std::sqrt(z1_squared), 1e-12);
  EXPECT_NEAR(sink.column("eC")[0], std::hypot(mean[0], mean[1], mean[2]), 1e-12);
  EXPECT_DOUBLE_EQ(sink.column("x1")[0], p[0][0] + delta[0][0]);
  EXPECT_DOUBLE_EQ(sink.column("psi4")[0], delta[3][2]);
  // The surface error contracts (k1 = 2 s^-1 on every axis) and the quadratures grow.
  EXPECT_LT(sink.column("z1norm").back(), sink.column("z1norm")[0]);
  EXPECT_GT(sink.column("wdot_L2_1").back(), 0.0);
  EXPECT_TRUE(std::isfinite(sink.column("tau5_r").back()));
}

TEST(FormationGenerator, GeneratedFilesValidateAgainstTheSchema) {
  if (std::system("/usr/bin/python3 -c 'import jsonschema' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with jsonschema (python3-jsonschema) is not available";
  const std::string schema = test::source_dir() + "/schema/diagram.schema.json";
  for (const auto& [spec, name] :
       {std::pair{spec_of(5), "schema_small"},
        std::pair{spec_of(30, Topology::kRing, Layout::kGrid), "schema_large"}}) {
    const std::string file = written(spec, name);
    const std::string command =
        "/usr/bin/python3 -c 'import json, jsonschema, sys; "
        "jsonschema.validate(json.load(open(sys.argv[2])), json.load(open(sys.argv[1])))' '" +
        schema + "' '" + file + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << file;
  }
}

// ---------------------------------------------------------------------------------------
// The command line.

TEST(FormationGeneratorCli, WritesADiagramThatFlotillaChecks) {
  const std::string file = test::temp_dir("formation_cli") + "/ring7.json";
  const test::CommandResult r = test::run_flotilla(
      "formation --vessels 7 --topology ring --layout grid --seed 3 --t-final 5 --out " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + file + ": 7 vessels, ring graph, grid layout"), std::string::npos)
      << r.out;
  const Json d = Json::parse(test::read_file(file));
  EXPECT_EQ(block_named(d, "vessel1")["params"]["a_d"], 2);
  EXPECT_EQ(d["parameters"]["seed"], 3);
  EXPECT_EQ(d["solver"]["t_final"], 5.0);
  FormationSpec spec = spec_of(7, Topology::kRing, Layout::kGrid);
  spec.seed = 3;
  EXPECT_EQ(block_named(d, "vessel2")["params"]["eta_initial"][2].get<double>(),
            initial_offsets(spec)[1][2]);

  const test::CommandResult check = test::run_flotilla("check " + file);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find(std::to_string(7 * kStatesPerVessel) + " continuous states"),
            std::string::npos)
      << check.out.substr(0, 300);
}

TEST(FormationGeneratorCli, BadArgumentsExitWithCodeTwoAndSayWhy) {
  const std::string dir = test::temp_dir("formation_cli_bad");
  const test::CommandResult zero =
      test::run_flotilla("formation --vessels 0 --out " + dir + "/a.json");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.err.find("vessels must be an integer from 1 to"), std::string::npos) << zero.err;
  EXPECT_FALSE(fs::exists(dir + "/a.json"));

  const test::CommandResult star =
      test::run_flotilla("formation --vessels 5 --topology star --out " + dir + "/b.json");
  EXPECT_EQ(star.exit_code, 2);
  EXPECT_NE(star.err.find("unknown topology 'star' (expected tree, chain or ring)"),
            std::string::npos)
      << star.err;

  const test::CommandResult missing = test::run_flotilla(
      "formation --vessels 5 --vessel-subsystem no/vessel.json --out " + dir + "/c.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("'no/vessel.json' does not exist"), std::string::npos) << missing.err;

  const test::CommandResult negative =
      test::run_flotilla("formation --vessels 5 --seed -1 --out " + dir + "/d.json");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--seed must be an integer >= 0, got -1"), std::string::npos)
      << negative.err;
}

}  // namespace
}  // namespace flotilla::generators::formation_generator_test
