// Running sweeps (SweepRunner) and what they report (cases.csv, summary.json/.md, sweep.json):
// results against closed forms, summary statistics against the cases, failed cases (a
// parameter that changes the structure, a solver failure) recorded with their reasons while
// the other cases complete, and the sweep's own errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/studies/sweep_report.hpp"
#include "framework/studies/sweep_runner.hpp"
#include "framework/studies/sweep_spec.hpp"
#include "tests/support/closed_forms.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::sweep_runner_test {
namespace {

namespace fs = std::filesystem;

using test::example_diagram;

using test::step_response;  // tests/support/closed_forms.hpp

// The first (and largest) overshoot of that response, at t = pi / wd.
double step_peak(double m, double c, double k, double force) {
  const double zeta = c / (2.0 * std::sqrt(k * m));
  return force / k * (1.0 + std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta)));
}

struct Sweep {
  SweepSpec spec;
  std::vector<SweepCase> cases;
  std::vector<CaseResult> results;
};

// Writes the sweep file into a fresh directory (with any further files) and runs every case.
Sweep run_sweep(const std::string& name, const std::string& sweep_json,
                const std::vector<std::pair<std::string, std::string>>& files = {}) {
  const std::string dir = test::temp_dir("sweep_runner_" + name);
  for (const auto& [file, text] : files) std::ofstream(dir + "/" + file) << text;
  std::ofstream(dir + "/sweep.json") << sweep_json;
  Sweep s;
  s.spec = load_sweep(dir + "/sweep.json");
  s.cases = expand_cases(s.spec);
  SweepRunner runner(s.spec, s.cases.front());
  for (const SweepCase& c : s.cases) s.results.push_back(runner.run(c));
  return s;
}

double metric(const CaseResult& r, const std::string& name) {
  for (const auto& [n, v] : r.metrics)
    if (n == name) return v;
  ADD_FAILURE() << "case " << r.index << " has no metric " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

// RFC 4180 rows (quoted fields may hold commas, doubled quotes and line breaks).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row(1);
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        row.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        row.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.emplace_back();
    } else if (c == '\n') {
      rows.push_back(row);
      row.assign(1, "");
    } else {
      row.back() += c;
    }
  }
  EXPECT_FALSE(quoted) << "unterminated quoted field";
  EXPECT_TRUE(row.size() == 1 && row[0].empty()) << "no line break at the end";
  return rows;
}

// x' = x^2, x(0) = x0: x(t) = 1 / (1/x0 - t), which escapes to infinity at t = 1/x0.
const char* kEscape = R"({
  "parameters": {"x0": 1.0},
  "blocks": [
    {"name": "x", "type": "Integrator", "params": {"initial_condition": "=x0"}},
    {"name": "square", "type": "Product", "params": {"inputs": 2}}
  ],
  "connections": [
    {"from": "x.y", "to": ["square.u1", "square.u2"]},
    {"from": "square.y", "to": "x.u"}
  ],
  "log": {"x": "x.y"},
  "solver": {"method": "bdf", "rtol": 1e-8, "atol": 1e-10, "t_final": 2.0, "output_interval": 0.01},
  "metrics": {"x_final": {"op": "final", "column": "x"}}
})";

// x' = v, x(0) = v for a vector parameter v: its length sets the widths.
const char* kVector = R"({
  "parameters": {"v": [1, 1]},
  "blocks": [
    {"name": "c", "type": "Constant", "params": {"value": "=v"}},
    {"name": "x", "type": "Integrator", "params": {"initial_condition": "=v"}}
  ],
  "connections": [{"from": "c.y", "to": "x.u"}],
  "log": {"x0": "x.y[0]"},
  "solver": {"method": "bdf", "t_final": 2.0, "output_interval": 0.5},
  "metrics": {"x0_final": {"op": "final", "column": "x0"}}
})";

TEST(SweepRunner, StepForceMatchesTheClosedFormForEveryDamping) {
  const Sweep s = run_sweep("closed_form", R"({
    "diagram": ")" + example_diagram("mass_spring_damper") +
                                               R"(",
    "variants": {"force": ["step", "sine"]},
    "parameters": {"c": [0.2, 0.4, 0.8]},
    "solver": {"t_final": 5}
  })");
  ASSERT_EQ(s.results.size(), 6u);
  const double cs[] = {0.2, 0.4, 0.8};
  for (std::size_t i = 0; i < 6; ++i) {
    const CaseResult& r = s.results[i];
    ASSERT_TRUE(r.completed) << i << ": " << r.message;
    EXPECT_EQ(r.index, static_cast<int>(i));
    EXPECT_TRUE(r.message.empty());
    EXPECT_GT(r.steps, 10);
    // Every metric of the diagram, in its order (the sweep names none).
    ASSERT_EQ(r.metrics.size(), 4u);
    EXPECT_EQ(r.metrics[0].first, "x_peak");
    EXPECT_EQ(r.metrics[1].first, "x_final");
    EXPECT_EQ(r.metrics[2].first, "x_rms_last10");
    EXPECT_EQ(r.metrics[3].first, "F_variation");
    EXPECT_EQ(s.cases[i].variants.at(0).second, i < 3 ? "step" : "sine");
    EXPECT_EQ(s.cases[i].parameters.at(0).second.get<double>(), cs[i % 3]);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    // x(5) to 1e-6 of the static deflection F/k = 0.25 (rtol 1e-9, as examples_test).
    EXPECT_NEAR(metric(s.results[i], "x_final"), step_response(5.0, 1.0, cs[i], 4.0, 1.0), 0.25e-6)
        << "c = " << cs[i];
    // The peak on the 0.01 s grid: below the true peak by at most |x''| dt^2 / 8 < 2e-5.
    const double peak = step_peak(1.0, cs[i], 4.0, 1.0);
    EXPECT_LE(metric(s.results[i], "x_peak"), peak + 1e-7) << "c = " << cs[i];
    EXPECT_GT(metric(s.results[i], "x_peak"), peak - 2e-5) << "c = " << cs[i];
    // The step jumps at t = 0 only: no variation on the grid.
    EXPECT_EQ(metric(s.results[i], "F_variation"), 0.0);
    // The sine force gives another response, with a force that varies.
    EXPECT_GT(std::fabs(metric(s.results[i + 3], "x_final") - metric(s.results[i], "x_final")),
              1e-3);
    EXPECT_GT(metric(s.results[i + 3], "F_variation"), 1.0);
  }
}

// Seeds as a Monte Carlo axis (here on the force amplitude, 1, 2, 3): a group per variant
// choice and damping, its statistics those of its cases.
TEST(SweepRunner, SummaryStatisticsAreThoseOfTheGroupsCases) {
  const Sweep s = run_sweep("summary", R"({
    "diagram": ")" + example_diagram("mass_spring_damper") +
                                           R"(",
    "description": "amplitude as the seed",
    "variants": {"force": ["step", "sine"]},
    "parameters": {"c": [0.4, 0.8]},
    "seeds": {"parameter": "force_amplitude", "count": 3, "first": 1},
    "solver": {"t_final": 4},
    "metrics": ["x_final", "x_peak"]
  })");
  ASSERT_EQ(s.results.size(), 12u);
  for (const CaseResult& r : s.results) {
    ASSERT_TRUE(r.completed) << r.message;
    ASSERT_EQ(r.metrics.size(), 2u);  // only the metrics the sweep names
  }
  // Seeds fastest; the response is linear in the amplitude.
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(s.cases[i].seed, static_cast<std::int64_t>(i % 3 + 1));
    const double unit = metric(s.results[i - i % 3], "x_final");
    EXPECT_NEAR(metric(s.results[i], "x_final"), unit * static_cast<double>(i % 3 + 1),
                1e-6 * std::fabs(unit) + 1e-9)
        << i;
  }

  const Json summary = sweep_summary(s.spec, s.cases, s.results);
  EXPECT_EQ(summary["seeds"], 3);
  EXPECT_EQ(summary["description"], "amplitude as the seed");
  const Json& groups = summary["groups"];
  ASSERT_EQ(groups.size(), 4u);
  const char* keys[] = {"force=step c=0.4", "force=step c=0.8", "force=sine c=0.4",
                        "force=sine c=0.8"};
  for (std::size_t g = 0; g < 4; ++g) {
    const Json& group = groups[g];
    EXPECT_EQ(group["group"], keys[g]);
    EXPECT_EQ(group["settings"]["force"], g < 2 ? "step" : "sine");
    EXPECT_EQ(group["settings"]["c"].get<double>(), g % 2 == 0 ? 0.4 : 0.8);
    EXPECT_EQ(group["cases"], 3);
    EXPECT_EQ(group["completed"], 3);
    EXPECT_EQ(group["failed"], 0);
    for (const std::string name : {"x_final", "x_peak"}) {
      std::vector<double> v;
      for (std::size_t i = 3 * g; i < 3 * g + 3; ++i) v.push_back(metric(s.results[i], name));
      const double mean = (v[0] + v[1] + v[2]) / 3.0;
      double squares = 0.0;
      for (double x : v) squares += (x - mean) * (x - mean);
      const double sd = std::sqrt(squares / 2.0);  // sample standard deviation, n - 1 = 2
      const Json& m = group["metrics"][name];
      const double scale = std::fabs(mean) + 1e-300;
      EXPECT_EQ(m["n"], 3);
      EXPECT_NEAR(m["mean"].get<double>(), mean, 1e-14 * scale) << keys[g] << " " << name;
      EXPECT_NEAR(m["std"].get<double>(), sd, 1e-13 * scale) << keys[g] << " " << name;
      EXPECT_EQ(m["min"].get<double>(), *std::min_element(v.begin(), v.end()));
      EXPECT_EQ(m["max"].get<double>(), *std::max_element(v.begin(), v.end()));
      // For the amplitudes 1, 2, 3 (linear response, x_peak = |x| scales too): mean 2 x1 and
      // sample std x1, hence std = |mean| / 2 (a population std would be |mean| / sqrt(6)).
      EXPECT_NEAR(m["std"].get<double>(), std::fabs(mean) / 2.0, 1e-6 * scale);
    }
  }
  const std::string md = summary_markdown(s.spec, summary);
  EXPECT_NE(md.find("amplitude as the seed"), std::string::npos) << md;
  EXPECT_NE(md.find("3 seeds (`force_amplitude` = 1 ... 3)"), std::string::npos) << md;
  EXPECT_NE(md.find("| force=sine c=0.8 | 3 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### x_final"), std::string::npos) << md;
  EXPECT_NE(md.find("### x_peak"), std::string::npos) << md;
}

// The first case of a choice of variants builds the diagram; a later case whose values
// change a width is refused, naming the block, and the cases after it still run.
TEST(SweepRunner, WidthChangeFailsThatCaseOnlyAndNamesTheBlock) {
  const Sweep s = run_sweep("width", R"({
    "diagram": "vector.json",
    "parameters": {"v": [[1, 1], [1, 1, 1], [2, 2]]}
  })",
                            {{"vector.json", kVector}});
  ASSERT_EQ(s.results.size(), 3u);
  ASSERT_TRUE(s.results[0].completed) << s.results[0].message;
  ASSERT_TRUE(s.results[2].completed) << s.results[2].message;
  EXPECT_NEAR(metric(s.results[0], "x0_final"), 1.0 + 1.0 * 2.0, 1e-9);  // v + v t
  EXPECT_NEAR(metric(s.results[2], "x0_final"), 2.0 + 2.0 * 2.0, 1e-9);
  const CaseResult& bad = s.results[1];
  EXPECT_FALSE(bad.completed);
  EXPECT_TRUE(bad.metrics.empty());
  EXPECT_EQ(bad.steps, 0);
  EXPECT_NE(bad.message.find("block 'c'"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("output 'y' has width 3 instead of 2"), std::string::npos)
      << bad.message;
  EXPECT_NE(bad.message.find("changes structure with these parameters"), std::string::npos)
      << bad.message;

  // A vector value has commas: its cell is quoted.
  const std::string csv = cases_csv(s.spec, s.cases, s.results);
  const auto rows = parse_csv(csv);
  ASSERT_EQ(rows.size(), 4u) << csv;
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "status", "v", "x0_final", "message"}));
  ASSERT_EQ(rows[1].size(), 5u) << csv;
  EXPECT_EQ(rows[1][1], "completed");
  EXPECT_EQ(rows[1][2], "[1,1]");  // quoted in the file, for its comma
  EXPECT_NEAR(std::stod(rows[1][3]), 3.0, 1e-12) << csv;
  EXPECT_EQ(rows[2][1], "failed");
  EXPECT_EQ(rows[2][3], "");  // no metrics for a failed case
  EXPECT_EQ(rows[2][4], bad.message);
  EXPECT_NE(csv.find("\n0,completed,\"[1,1]\","), std::string::npos) << csv;
}

// The structure is that of the first case, not of the diagram's defaults (T = 0.1): a sweep
// whose values all share another sample time runs; a case with a different one is refused.
TEST(SweepRunner, SampleTimeChangeFailsThatCaseOnlyAndNamesTheBlock) {
  const Sweep s = run_sweep("sample_time", R"({
    "diagram": ")" + example_diagram("sampled_data_loop") +
                                               R"(",
    "parameters": {"T": [0.2, 0.2, 0.1, 0.2], "Kp": [1.5]},
    "solver": {"t_final": 1}
  })");
  ASSERT_EQ(s.results.size(), 4u);
  for (const std::size_t i : {0, 1, 3}) EXPECT_TRUE(s.results[i].completed) << s.results[i].message;
  EXPECT_FALSE(s.results[2].completed);
  EXPECT_NE(s.results[2].message.find("block 'sampler'"), std::string::npos)
      << s.results[2].message;
  EXPECT_NE(s.results[2].message.find("its sample time differs"), std::string::npos)
      << s.results[2].message;
}

// Under mpirun, rank r runs the cases r, r + K, ...: each case's result must not depend on
// which other cases its runner ran. The structure is that of the first case of the variant
// choices even on a runner that does not run it (and the diagram's own values' when that
// case does not load).
TEST(SweepRunner, ResultsDoNotDependOnWhichCasesARunnerRuns) {
  for (const std::string values : {"[0.2, 0.1, 0.2, 0.1, 0.2]", "[-1, 0.2, 0.1, 0.2, 0.1]"}) {
    const Sweep s = run_sweep("ranks", R"({"diagram": ")" + example_diagram("sampled_data_loop") +
                                           R"(", "parameters": {"T": )" + values +
                                           R"(}, "solver": {"t_final": 1}})");
    ASSERT_EQ(s.results.size(), 5u);
    // One process: the first case's T serves (the defaults' T = 0.1 when T = -1 fails).
    const bool first_loads = values[1] != '-';
    for (std::size_t i = 0; i < 5; ++i) {
      const double T = s.cases[i].parameters.at(0).second.get<double>();
      const bool expected = first_loads ? T == 0.2 : T == 0.1;
      EXPECT_EQ(s.results[i].completed, expected)
          << values << " case " << i << ": " << s.results[i].message;
    }
    if (!first_loads) {
      EXPECT_NE(s.results[0].message.find("sample"), std::string::npos) << s.results[0].message;
    }
    // Two ranks: each with its own runner, over its share of the cases.
    for (int rank = 0; rank < 2; ++rank) {
      SweepRunner runner(s.spec, s.cases.front());
      for (std::size_t i = static_cast<std::size_t>(rank); i < 5; i += 2) {
        const CaseResult r = runner.run(s.cases[i]);
        EXPECT_EQ(r.completed, s.results[i].completed) << values << " case " << i;
        EXPECT_EQ(r.message, s.results[i].message) << values << " case " << i;
        EXPECT_EQ(r.metrics, s.results[i].metrics) << values << " case " << i;
        EXPECT_EQ(r.steps, s.results[i].steps) << values << " case " << i;
      }
    }
  }
}

// The cases read the diagram's files once, as the runner first loaded them: files changed
// (here: the diagram and its subsystem spoilt) during the sweep change no case, and the cases'
// results are those of the file as it was (x(5) of the step response against its closed form).
TEST(SweepRunner, CasesReadTheDiagramFilesOnce) {
  const std::string dir = test::temp_dir("sweep_runner_files_once");
  const std::string diagram = dir + "/msd.json";
  fs::copy_file(example_diagram("mass_spring_damper"), diagram,
                fs::copy_options::overwrite_existing);
  const std::string plant = dir + "/subsystems/mass_spring_damper_plant.json";
  fs::create_directories(dir + "/subsystems");
  fs::copy_file(test::source_dir() + "/diagrams/examples/subsystems/mass_spring_damper_plant.json",
                plant, fs::copy_options::overwrite_existing);
  std::ofstream(dir + "/sweep.json")
      << R"({"diagram": "msd.json", "parameters": {"c": [0.2, 0.4]}, "solver": {"t_final": 5}})";
  const SweepSpec spec = load_sweep(dir + "/sweep.json");
  const std::vector<SweepCase> cases = expand_cases(spec);
  SweepRunner runner(spec, cases.front());
  std::ofstream(diagram, std::ios::trunc) << "{ not json";
  std::ofstream(plant, std::ios::trunc) << "[]";
  for (const SweepCase& c : cases) {
    const CaseResult r = runner.run(c);
    ASSERT_TRUE(r.completed) << r.message;
    const double damping = c.parameters.at(0).second.get<double>();
    EXPECT_NEAR(metric(r, "x_final"), step_response(5.0, 1.0, damping, 4.0, 1.0), 0.25e-6);
  }
  // A runner made now reads the spoilt file.
  EXPECT_THROW(SweepRunner(spec, cases.front()), DiagramError);
}

TEST(SweepRunner, SolverFailureIsRecordedWithItsReasonAndQuotedInTheCsv) {
  const Sweep s = run_sweep("solver_failure", R"({
    "diagram": "escape.json",
    "parameters": {"x0": [0.25, 1, 0.1]}
  })",
                            {{"escape.json", kEscape}});
  ASSERT_EQ(s.results.size(), 3u);
  for (const std::size_t i : {0, 2}) {
    ASSERT_TRUE(s.results[i].completed) << s.results[i].message;
    const double x0 = s.cases[i].parameters.at(0).second.get<double>();
    // x(2) = 1 / (1/x0 - 2): 0.5 and 0.125, to 1e-5 relative (rtol 1e-8 on a growing solution).
    const double exact = 1.0 / (1.0 / x0 - 2.0);
    EXPECT_NEAR(metric(s.results[i], "x_final"), exact, 1e-5 * exact) << "x0 = " << x0;
  }
  const CaseResult& bad = s.results[1];  // escapes at t = 1
  EXPECT_FALSE(bad.completed);
  EXPECT_TRUE(bad.metrics.empty());
  EXPECT_GT(bad.steps, 0);
  EXPECT_EQ(bad.message.rfind("solver failed at t = 0.99", 0), 0u) << bad.message;

  // The message (CVODE's, with commas) round-trips through cases.csv, quoted.
  ASSERT_NE(bad.message.find(','), std::string::npos) << bad.message;
  const std::string csv = cases_csv(s.spec, s.cases, s.results);
  const auto rows = parse_csv(csv);
  ASSERT_EQ(rows.size(), 4u) << csv;
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "status", "x0", "x_final", "message"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"1", "failed", "1", "", bad.message}));
  EXPECT_NE(csv.find("\n1,failed,1,,\"" + bad.message + "\"\n"), std::string::npos) << csv;
  EXPECT_EQ(rows[1][3], format_number(metric(s.results[0], "x_final")));

  const Json summary = sweep_summary(s.spec, s.cases, s.results);
  ASSERT_EQ(summary["groups"].size(), 3u);
  EXPECT_EQ(summary["groups"][1]["failed"], 1);
  EXPECT_EQ(summary["groups"][1]["completed"], 0);
  EXPECT_TRUE(summary["groups"][1]["metrics"].empty());  // no statistics of failed cases
  EXPECT_EQ(summary["groups"][2]["metrics"]["x_final"]["n"], 1);
  EXPECT_EQ(summary["groups"][2]["metrics"]["x_final"]["std"], 0.0);  // one case
}

// The case after a solver failure re-uses the failed case's simulator and integrator (its
// CVODE memory, after the failure; KLU's analysis): its numbers are those of a runner that
// runs it alone, with each linear solver.
TEST(SweepRunner, ACaseAfterAFailedOneIsAsIfRunAlone) {
  for (const std::string solver : {"dense", "klu", "krylov"}) {
    const Sweep s = run_sweep("after_failure_" + solver, R"({
      "diagram": "escape.json",
      "parameters": {"x0": [0.25, 1, 0.1]},
      "solver": {"linear_solver": ")" + solver + R"("}
    })",
                              {{"escape.json", kEscape}});
    ASSERT_EQ(s.results.size(), 3u);
    ASSERT_FALSE(s.results[1].completed) << solver;
    SweepRunner alone(s.spec, s.cases.front());
    const CaseResult r = alone.run(s.cases[2]);
    ASSERT_TRUE(r.completed) << solver << ": " << r.message;
    EXPECT_EQ(r.metrics, s.results[2].metrics) << solver;  // to the bit
    EXPECT_EQ(r.steps, s.results[2].steps) << solver;
  }
}

// A metric window may depend on a parameter: each case uses its own ("last": W).
TEST(SweepRunner, MetricWindowsFollowTheCaseParameters) {
  const char* ramp = R"({
    "parameters": {"W": 1.0},
    "blocks": [
      {"name": "one", "type": "Constant", "params": {"value": 1.0}},
      {"name": "x", "type": "Integrator", "params": {"initial_condition": 0.0}}
    ],
    "connections": [{"from": "one.y", "to": "x.u"}],
    "log": {"x": "x.y"},
    "solver": {"method": "bdf", "t_final": 4, "output_interval": 0.5},
    "metrics": {"x_min_last_W": {"op": "min", "column": "x", "last": "=W"}}
  })";
  const Sweep s = run_sweep("window", R"({"diagram": "ramp.json", "parameters": {"W": [1, 3]}})",
                            {{"ramp.json", ramp}});
  ASSERT_EQ(s.results.size(), 2u);
  // x(t) = t: the minimum over the last W seconds of [0, 4] is 4 - W.
  EXPECT_NEAR(metric(s.results[0], "x_min_last_W"), 3.0, 1e-9);
  EXPECT_NEAR(metric(s.results[1], "x_min_last_W"), 1.0, 1e-9);
}

// The sweep's own mistakes are errors naming the sweep file, before any case runs.
TEST(SweepRunner, SweepErrorsNameTheSweepFile) {
  const std::string dir = test::temp_dir("sweep_runner_errors");
  auto error_of = [&](const std::string& name, const std::string& json) -> std::string {
    const std::string file = dir + "/" + name + ".json";
    std::ofstream(file) << json;
    const SweepSpec spec = load_sweep(file);
    const std::vector<SweepCase> cases = expand_cases(spec);
    try {
      SweepRunner runner(spec, cases.front());
    } catch (const DiagramError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
      return message;
    }
    ADD_FAILURE() << "no error for " << name;
    return "";
  };
  const std::string msd = example_diagram("mass_spring_damper");
  const std::string metric =
      error_of("metric", R"({"diagram": ")" + msd + R"(", "metrics": ["x_final", "x_nope"]})");
  EXPECT_NE(metric.find(": /metrics: 'x_nope' is not a metric of " + msd +
                        " (its metrics: x_peak, x_final, x_rms_last10, F_variation)"),
            std::string::npos)
      << metric;
  const std::string parameter =
      error_of("parameter", R"({"diagram": ")" + msd + R"(", "parameters": {"mass": [1]}})");
  EXPECT_NE(parameter.find(": /parameters/mass: 'mass' is not a parameter of " + msd),
            std::string::npos)
      << parameter;
  const std::string seed =
      error_of("seed", R"({"diagram": ")" + msd + R"(", "seeds": {"count": 2}})");
  EXPECT_NE(seed.find(": /seeds/parameter: 'seed' is not a parameter of"), std::string::npos)
      << seed;
  const std::string choice = error_of(
      "choice", R"({"diagram": ")" + msd + R"(", "variants": {"force": ["step", "ramp"]}})");
  EXPECT_NE(choice.find(": /variants/force/1: 'ramp' is not a choice of variant 'force'"),
            std::string::npos)
      << choice;
  EXPECT_NE(choice.find("(its choices: step, sine)"), std::string::npos) << choice;
  const std::string variant =
      error_of("variant", R"({"diagram": ")" + msd + R"(", "variants": {"shape": ["round"]}})");
  EXPECT_NE(variant.find("no variant 'shape'"), std::string::npos) << variant;
  const std::string missing = error_of("missing", R"({"diagram": "no_such_diagram.json"})");
  EXPECT_NE(missing.find("the diagram " + dir + "/no_such_diagram.json: "), std::string::npos)
      << missing;
  const std::string solver =
      error_of("solver", R"({"diagram": ")" + msd + R"(", "solver": {"method": "euler"}})");
  EXPECT_NE(solver.find(": /solver: "), std::string::npos) << solver;
}

// cases.csv by RFC 4180: commas, quotes and line breaks in a field are quoted.
TEST(SweepReport, CasesCsvQuotesFieldsWithCommasQuotesAndLineBreaks) {
  SweepSpec spec;
  spec.file = "s.json";
  spec.variants = {{"mode, kind", {"a"}}};
  spec.parameters = {{"p", {Json(0.1)}}};
  spec.seed_count = 1;
  const std::vector<SweepCase> cases = expand_cases(spec);
  ASSERT_EQ(cases.size(), 1u);
  CaseResult r;
  r.message = "bad \"value\", here\nand there";
  const std::string csv = cases_csv(spec, cases, {r});
  EXPECT_EQ(csv,
            "case,status,\"mode, kind\",p,seed,message\n"
            "0,failed,a,0.1,1,\"bad \"\"value\"\", here\nand there\"\n");
  const auto rows = parse_csv(csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].back(), r.message);
}

// What rank 0 receives from the others: the same result, a missing number as null.
TEST(SweepReport, CaseResultsRoundTripThroughJson) {
  CaseResult r;
  r.index = 7;
  r.completed = true;
  r.message = "m";
  r.steps = 123;
  r.wall_seconds = 0.25;
  r.run_seconds = 0.125;
  r.metrics = {{"a", 0.1}, {"b[vessel 1]", -2.5e-300}, {"c", std::nan("")}};
  const Json j = to_json(r);
  EXPECT_TRUE(j["metrics"][2][1].is_null());
  const CaseResult back = case_result_from_json(Json::parse(j.dump()));
  EXPECT_EQ(back.index, 7);
  EXPECT_TRUE(back.completed);
  EXPECT_EQ(back.message, "m");
  EXPECT_EQ(back.steps, 123);
  EXPECT_EQ(back.wall_seconds, 0.25);
  EXPECT_EQ(back.run_seconds, 0.125);
  ASSERT_EQ(back.metrics.size(), 3u);
  EXPECT_EQ(back.metrics[0], r.metrics[0]);
  EXPECT_EQ(back.metrics[1], r.metrics[1]);  // shortest round trip: bit for bit
  EXPECT_EQ(back.metrics[2].first, "c");
  EXPECT_TRUE(std::isnan(back.metrics[2].second));
}

TEST(SweepReport, WritesFourFilesAndNoPartialOnes) {
  const Sweep s = run_sweep("outputs", R"({
    "diagram": ")" + example_diagram("mass_spring_damper") +
                                           R"(",
    "parameters": {"c": [0.4, 0.8]},
    "solver": {"t_final": 2},
    "metrics": ["x_final"]
  })");
  const std::string out = test::temp_dir("sweep_report_outputs") + "/nested/out";
  SweepRunInfo info;
  info.ranks = 3;
  info.wall_seconds = 1.5;
  write_sweep_outputs(out, s.spec, s.cases, s.results, info);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"cases.csv", "summary.json", "summary.md", "sweep.json"}));
  EXPECT_EQ(test::read_file(out + "/cases.csv"), cases_csv(s.spec, s.cases, s.results));
  const Json summary = Json::parse(test::read_file(out + "/summary.json"));
  EXPECT_EQ(summary, sweep_summary(s.spec, s.cases, s.results));
  EXPECT_EQ(test::read_file(out + "/summary.md"), summary_markdown(s.spec, summary));
  const Json run = Json::parse(test::read_file(out + "/sweep.json"));
  EXPECT_EQ(run["sweep"], s.spec.file);
  EXPECT_EQ(run["diagram"], s.spec.diagram);
  EXPECT_EQ(run["cases"], 2);
  EXPECT_EQ(run["failed"], 0);
  EXPECT_EQ(run["ranks"], 3);
  EXPECT_EQ(run["wall_seconds"], 1.5);
  EXPECT_EQ(run["steps"], s.results[0].steps + s.results[1].steps);
  EXPECT_NEAR(run["case_seconds"].get<double>(),
              s.results[0].wall_seconds + s.results[1].wall_seconds, 1e-12);
}

}  // namespace
}  // namespace flotilla::sweep_runner_test
