// Sweep files (docs/sweeps.md): parsing of lists, value objects and ranges, the order and
// number of the cases they expand to, group keys, and the errors (each names the sweep file
// and the JSON path of the offending value).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/studies/sweep_spec.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::sweep_spec_test {
namespace {

namespace fs = std::filesystem;

// Writes `text` as DIR/NAME in a fresh directory of this test and returns its path.
std::string write_sweep(const std::string& dir_name, const std::string& text,
                        const std::string& name = "sweep.json") {
  const std::string path = test::temp_dir("sweep_spec_" + dir_name) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

SweepSpec parse(const std::string& dir_name, const std::string& text) {
  return load_sweep(write_sweep(dir_name, text));
}

// The values of the sweep's only parameter axis, as numbers.
std::vector<double> axis_of(const std::string& dir_name, const std::string& range) {
  const SweepSpec spec =
      parse(dir_name, R"({"diagram": "d.json", "parameters": {"p": )" + range + "}}");
  EXPECT_EQ(spec.parameters.size(), 1u);
  std::vector<double> out;
  for (const Json& v : spec.parameters.at(0).values) out.push_back(v.get<double>());
  return out;
}

TEST(SweepSpec, ParsesEveryKeyKeepingFileOrder) {
  const std::string path = write_sweep("every_key", R"({
    "$schema": "../schema/sweep.schema.json",
    "name": "n", "comment": "c",
    "description": "damping against force",
    "diagram": "../examples/msd.json",
    "variants": {"zeta": ["b", "a"], "alpha": ["x"]},
    "parameters": {"k": {"values": [4, 9]}, "c": [0.2, "=2*k", [1, 2]]},
    "seeds": {"count": 3, "first": 7, "parameter": "s"},
    "solver": {"method": "adams", "linear_solver": "none", "rtol": 1e-7, "atol": 1e-9,
               "t_final": 12.5, "output_interval": 0.25, "max_step": 0.5},
    "metrics": ["x_final", "x_peak"]
  })");
  const SweepSpec s = load_sweep(path);
  EXPECT_EQ(s.file, path);
  // Relative to the sweep file's folder, normalised.
  EXPECT_EQ(s.diagram, (fs::path(path).parent_path().parent_path() / "examples/msd.json").string());
  EXPECT_EQ(s.description, "damping against force");
  // Variants and parameters in file order (not sorted).
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].first, "zeta");
  EXPECT_EQ(s.variants[0].second, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(s.variants[1].first, "alpha");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].name, "k");
  EXPECT_EQ(s.parameters[0].values, (std::vector<Json>{4, 9}));
  EXPECT_EQ(s.parameters[1].name, "c");
  // A list keeps any JSON value (an expression, a vector) for the diagram to evaluate.
  EXPECT_EQ(s.parameters[1].values, (std::vector<Json>{0.2, "=2*k", Json::array({1, 2})}));
  EXPECT_EQ(s.seed_count, 3);
  EXPECT_EQ(s.first_seed, 7);
  EXPECT_EQ(s.seed_parameter, "s");
  EXPECT_EQ(s.solver.method, "adams");
  EXPECT_EQ(s.solver.linear_solver, "none");
  EXPECT_EQ(s.solver.rtol, 1e-7);
  EXPECT_EQ(s.solver.atol, 1e-9);
  EXPECT_EQ(s.solver.t_final, 12.5);
  EXPECT_EQ(s.solver.output_interval, 0.25);
  EXPECT_EQ(s.solver.max_step, 0.5);
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"x_final", "x_peak"}));
}

TEST(SweepSpec, DefaultsOfAMinimalFile) {
  const SweepSpec s = parse("minimal", R"({"diagram": "/abs/d.json"})");
  EXPECT_EQ(s.diagram, "/abs/d.json");  // an absolute path is kept
  EXPECT_TRUE(s.description.empty());
  EXPECT_TRUE(s.variants.empty());
  EXPECT_TRUE(s.parameters.empty());
  EXPECT_EQ(s.seed_count, 0);
  EXPECT_EQ(s.seed_parameter, "seed");
  EXPECT_EQ(s.first_seed, 1);
  EXPECT_TRUE(s.metrics.empty());
  EXPECT_FALSE(s.solver.method || s.solver.linear_solver || s.solver.rtol || s.solver.atol ||
               s.solver.t_final || s.solver.output_interval || s.solver.max_step);
  // One case: the diagram as it is.
  const std::vector<SweepCase> cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].group_key(), "");
  EXPECT_FALSE(cases[0].seed.has_value());
  // Seeds without "first" and "parameter".
  const SweepSpec t = parse("minimal_seeds", R"({"diagram": "d.json", "seeds": {"count": 2}})");
  EXPECT_EQ(t.seed_count, 2);
  EXPECT_EQ(t.first_seed, 1);
  EXPECT_EQ(t.seed_parameter, "seed");
}

// Linear ranges: the ends exactly as written, the interior values the doubles nearest to
// the decimal values (no 0.30000000000000004).
TEST(SweepSpec, LinearCountRangeHasExactEndsAndInteriorValues) {
  EXPECT_EQ(axis_of("lin_a", R"({"from": 0.1, "to": 0.5, "count": 5})"),
            (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(axis_of("lin_b", R"({"from": 0, "to": 1, "count": 4, "scale": "linear"})"),
            (std::vector<double>{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}));
  EXPECT_EQ(axis_of("lin_c", R"({"from": -1, "to": 1, "count": 3})"),
            (std::vector<double>{-1.0, 0.0, 1.0}));
  EXPECT_EQ(axis_of("lin_d", R"({"from": 1, "to": 0, "count": 3})"),  // descending
            (std::vector<double>{1.0, 0.5, 0.0}));
  EXPECT_EQ(axis_of("lin_e", R"({"from": 2.5, "to": 7, "count": 1})"), (std::vector<double>{2.5}));
  // Ends that are no short decimals: kept exactly, the interior evenly spaced.
  const double a = 1.0 / 3.0, b = std::sqrt(2.0);
  const std::vector<double> v = axis_of("lin_f", R"({"from": )" + format_number(a) + R"(, "to": )" +
                                                     format_number(b) + R"(, "count": 5})");
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), a);
  EXPECT_EQ(v.back(), b);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(v[k], a + k * (b - a) / 4, 1e-15) << k;
}

TEST(SweepSpec, LogRangeHasExactEndsAndGeometricInterior) {
  // Decades: exact powers of ten.
  EXPECT_EQ(axis_of("log_a", R"({"from": 1, "to": 1000, "count": 4, "scale": "log"})"),
            (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
  EXPECT_EQ(axis_of("log_b", R"({"from": 100, "to": 100000, "count": 4, "scale": "log"})"),
            (std::vector<double>{1e2, 1e3, 1e4, 1e5}));
  // Otherwise a constant ratio (to / from)^(1 / (count - 1)), to 1e-14 relative.
  const std::vector<double> v =
      axis_of("log_c", R"({"from": 2, "to": 8, "count": 5, "scale": "log"})");
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), 2.0);
  EXPECT_EQ(v.back(), 8.0);
  for (int k = 1; k < 4; ++k)
    EXPECT_NEAR(v[k], 2.0 * std::pow(std::sqrt(2.0), k), 1e-14 * v[k]) << k;
  EXPECT_NEAR(v[2], 4.0, 4e-15);
  const std::vector<double> w =
      axis_of("log_d", R"({"from": 0.003, "to": 7, "count": 6, "scale": "log"})");
  ASSERT_EQ(w.size(), 6u);
  EXPECT_EQ(w.front(), 0.003);
  EXPECT_EQ(w.back(), 7.0);
  const double ratio = std::pow(7.0 / 0.003, 0.2);
  for (int k = 1; k < 6; ++k) EXPECT_NEAR(w[k] / w[k - 1], ratio, 1e-13 * ratio) << k;
}

TEST(SweepSpec, StepRangeCountsExactlyAndStopsAtTo) {
  EXPECT_EQ(axis_of("step_a", R"({"from": 0, "to": 0.5, "step": 0.1})"),
            (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5}));
  // 0.3 / 0.1 is 2.9999999999999996 in binary: still 4 values, the last exactly 0.3.
  EXPECT_EQ(axis_of("step_b", R"({"from": 0, "to": 0.3, "step": 0.1})"),
            (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  // `to` off the grid: the last value is the largest that does not pass it.
  EXPECT_EQ(axis_of("step_c", R"({"from": 1, "to": 2, "step": 0.3})"),
            (std::vector<double>{1.0, 1.3, 1.6, 1.9}));
  EXPECT_EQ(axis_of("step_d", R"({"from": -0.2, "to": 0.2, "step": 0.1})"),
            (std::vector<double>{-0.2, -0.1, 0.0, 0.1, 0.2}));
  EXPECT_EQ(axis_of("step_e", R"({"from": 5, "to": 5, "step": 1})"), (std::vector<double>{5.0}));
  // A step that is no short decimal: from + k step.
  const double third = 1.0 / 3.0;
  const std::vector<double> v =
      axis_of("step_f", R"({"from": 0, "to": 1, "step": )" + format_number(third) + "}");
  ASSERT_EQ(v.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(v[k], k * third, 1e-15) << k;
}

// Variants outermost (in file order), then the parameters (the last fastest), then seeds.
TEST(SweepSpec, ExpandsVariantsThenParametersThenSeeds) {
  const SweepSpec spec = parse("order", R"({
    "diagram": "d.json",
    "variants": {"v": ["a", "b"], "w": ["x"]},
    "parameters": {"p": [1, 2, 3], "q": {"from": 10, "to": 20, "count": 2}},
    "seeds": {"count": 2, "first": 5, "parameter": "s"}
  })");
  const std::vector<SweepCase> cases = expand_cases(spec);
  ASSERT_EQ(cases.size(), 2u * 1u * 3u * 2u * 2u);
  std::size_t i = 0;
  for (const std::string v : {"a", "b"})
    for (const int p : {1, 2, 3})
      for (const double q : {10.0, 20.0})
        for (const std::int64_t seed : {5, 6}) {
          const SweepCase& c = cases.at(i);
          EXPECT_EQ(c.index, static_cast<int>(i));
          ASSERT_EQ(c.variants.size(), 2u);
          EXPECT_EQ(c.variants[0], (std::pair<std::string, std::string>{"v", v})) << i;
          EXPECT_EQ(c.variants[1], (std::pair<std::string, std::string>{"w", "x"})) << i;
          ASSERT_EQ(c.parameters.size(), 2u);
          EXPECT_EQ(c.parameters[0].first, "p");
          EXPECT_EQ(c.parameters[0].second, p) << i;
          EXPECT_EQ(c.parameters[1].first, "q");
          EXPECT_EQ(c.parameters[1].second.get<double>(), q) << i;
          EXPECT_EQ(c.seed, seed) << i;
          ++i;
        }
}

TEST(SweepSpec, GroupKeyNamesVariantsAndParametersButNotTheSeed) {
  const SweepSpec spec = parse("group_key", R"({
    "diagram": "d.json",
    "variants": {"force": ["step"]},
    "parameters": {"c": [0.1, 2e-7], "label": ["fast"], "x0": [[1, 2]]},
    "seeds": {"count": 2}
  })");
  const std::vector<SweepCase> cases = expand_cases(spec);
  ASSERT_EQ(cases.size(), 4u);
  // Numbers in shortest round-trip form, strings as they are, other values as JSON.
  EXPECT_EQ(cases[0].group_key(), "force=step c=0.1 label=fast x0=[1,2]");
  EXPECT_EQ(cases[1].group_key(), cases[0].group_key());  // only the seed differs
  EXPECT_EQ(cases[2].group_key(), "force=step c=2e-07 label=fast x0=[1,2]");
  EXPECT_EQ(cases[3].group_key(), cases[2].group_key());
  EXPECT_EQ(cases[0].seed, 1);
  EXPECT_EQ(cases[1].seed, 2);
  SweepCase bare;
  EXPECT_EQ(bare.group_key(), "");
}

struct BadSweep {
  const char* name;
  const char* json;
  const char* path;  // the JSON path the message must name
  const char* what;  // and what it must say
};

void PrintTo(const BadSweep& bad, std::ostream* os) {
  *os << bad.name;
}

class SweepSpecError : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepSpecError, NamesTheFileAndTheJsonPath) {
  const BadSweep& bad = GetParam();
  const std::string file = write_sweep(std::string("bad_") + bad.name, bad.json);
  try {
    load_sweep(file);
    FAIL() << "no error for " << bad.json;
  } catch (const DiagramError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file + ": " + bad.path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(bad.what), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, SweepSpecError,
    ::testing::Values(
        BadSweep{"not_an_object", "[1, 2]", "/", "expected a sweep object"},
        BadSweep{"missing_diagram", R"({"parameters": {"c": [1]}})", "/",
                 "a sweep needs \"diagram\""},
        BadSweep{"diagram_not_a_string", R"({"diagram": 3})", "/diagram",
                 "expected a string, got number"},
        BadSweep{"unknown_top_key", R"({"diagram": "d.json", "paramters": {}})", "/paramters",
                 "unknown key 'paramters' (allowed here: "},
        BadSweep{"unknown_range_key",
                 R"({"diagram": "d.json", "parameters": {"c": {"from": 0, "to": 1, "cnt": 3}}})",
                 "/parameters/c/cnt", "unknown key 'cnt'"},
        BadSweep{"unknown_seeds_key", R"({"diagram": "d.json", "seeds": {"count": 2, "frist": 1}})",
                 "/seeds/frist", "unknown key 'frist'"},
        BadSweep{"unknown_solver_key", R"({"diagram": "d.json", "solver": {"tfinal": 3}})",
                 "/solver/tfinal", "unknown key 'tfinal'"},
        BadSweep{"empty_list", R"({"diagram": "d.json", "parameters": {"c": []}})", "/parameters/c",
                 "expected at least one value"},
        BadSweep{"empty_values", R"({"diagram": "d.json", "parameters": {"c": {"values": []}}})",
                 "/parameters/c/values", "expected at least one value"},
        BadSweep{"values_and_range",
                 R"({"diagram": "d.json", "parameters": {"c": {"values": [1], "count": 2}}})",
                 "/parameters/c/count", "give either \"values\" or a range"},
        BadSweep{"empty_choices", R"({"diagram": "d.json", "variants": {"force": []}})",
                 "/variants/force", "expected a non-empty array of choices"},
        BadSweep{"choice_not_a_string", R"({"diagram": "d.json", "variants": {"force": ["a", 1]}})",
                 "/variants/force/1", "expected a string"},
        BadSweep{"range_without_count_or_step",
                 R"({"diagram": "d.json", "parameters": {"c": {"from": 0, "to": 1}}})",
                 "/parameters/c", "a range needs exactly one of \"count\" and \"step\""},
        BadSweep{"range_with_count_and_step",
                 R"({"diagram": "d.json",
                     "parameters": {"c": {"from": 0, "to": 1, "count": 3, "step": 0.5}}})",
                 "/parameters/c", "a range needs exactly one of \"count\" and \"step\""},
        BadSweep{"range_without_to", R"({"diagram": "d.json", "parameters": {"c": {"from": 0}}})",
                 "/parameters/c", "a range needs \"from\" and \"to\""},
        BadSweep{
            "from_not_a_number",
            R"({"diagram": "d.json", "parameters": {"c": {"from": "0", "to": 1, "count": 2}}})",
            "/parameters/c/from", "expected a number, got string"},
        BadSweep{"log_from_zero",
                 R"({"diagram": "d.json",
                     "parameters": {"c": {"from": 0, "to": 1, "count": 3, "scale": "log"}}})",
                 "/parameters/c", "a log range needs from > 0 and to > 0"},
        BadSweep{"log_from_negative",
                 R"({"diagram": "d.json",
                     "parameters": {"c": {"from": -1, "to": 1, "count": 3, "scale": "log"}}})",
                 "/parameters/c", "a log range needs from > 0 and to > 0"},
        BadSweep{"log_with_step",
                 R"({"diagram": "d.json",
                     "parameters": {"c": {"from": 1, "to": 10, "step": 1, "scale": "log"}}})",
                 "/parameters/c/step", "a log range takes \"count\", not \"step\""},
        BadSweep{"bad_scale",
                 R"({"diagram": "d.json",
                     "parameters": {"c": {"from": 1, "to": 10, "count": 2, "scale": "exp"}}})",
                 "/parameters/c/scale", "expected \"linear\" or \"log\""},
        BadSweep{
            "count_fraction",
            R"({"diagram": "d.json", "parameters": {"c": {"from": 0, "to": 1, "count": 2.5}}})",
            "/parameters/c/count", "expected an integer from 1 to 1000000, got 2.5"},
        BadSweep{"count_zero",
                 R"({"diagram": "d.json", "parameters": {"c": {"from": 0, "to": 1, "count": 0}}})",
                 "/parameters/c/count", "expected an integer from 1 to 1000000, got 0"},
        BadSweep{"step_zero",
                 R"({"diagram": "d.json", "parameters": {"c": {"from": 0, "to": 1, "step": 0}}})",
                 "/parameters/c/step", "expected a step > 0"},
        BadSweep{"step_range_empty",
                 R"({"diagram": "d.json", "parameters": {"c": {"from": 1, "to": 0, "step": 0.5}}})",
                 "/parameters/c", "the range is empty (to < from)"},
        BadSweep{"seeds_count_fraction", R"({"diagram": "d.json", "seeds": {"count": 2.5}})",
                 "/seeds/count", "expected an integer from 1 to 1000000, got 2.5"},
        BadSweep{"seeds_count_string", R"({"diagram": "d.json", "seeds": {"count": "20"}})",
                 "/seeds/count", "expected a number, got string"},
        BadSweep{"seeds_without_count", R"({"diagram": "d.json", "seeds": {"first": 1}})", "/seeds",
                 "needs \"count\""},
        BadSweep{"seeds_first_negative",
                 R"({"diagram": "d.json", "seeds": {"count": 2, "first": -1}})", "/seeds/first",
                 "expected an integer >= 0"},
        BadSweep{"seed_parameter_also_swept",
                 R"({"diagram": "d.json", "parameters": {"seed": [1, 2]}, "seeds": {"count": 2}})",
                 "/parameters/seed", "'seed' is the seed parameter, swept by \"seeds\""},
        BadSweep{"named_seed_parameter_also_swept",
                 R"({"diagram": "d.json", "parameters": {"k": [1], "s": [1, 2]},
                     "seeds": {"count": 2, "parameter": "s"}})",
                 "/parameters/s", "'s' is the seed parameter"},
        BadSweep{"too_many_cases",
                 R"({"diagram": "d.json",
                     "parameters": {"a": {"from": 0, "to": 1, "count": 1000},
                                    "b": {"from": 0, "to": 1, "count": 1000},
                                    "c": [1, 2]}})",
                 "/", "the sweep has more than 1000000 cases"},
        BadSweep{"too_many_cases_with_seeds",
                 R"({"diagram": "d.json", "variants": {"v": ["a", "b"]},
                     "seeds": {"count": 1000000}})",
                 "/", "the sweep has more than 1000000 cases"},
        BadSweep{"metrics_not_an_array", R"({"diagram": "d.json", "metrics": "x_final"})",
                 "/metrics", "expected an array of the diagram's metric names"},
        BadSweep{"metric_not_a_string", R"({"diagram": "d.json", "metrics": ["x", 2]})",
                 "/metrics/1", "expected a string"},
        BadSweep{"solver_rtol_string", R"({"diagram": "d.json", "solver": {"rtol": "1e-6"}})",
                 "/solver/rtol", "expected a number, got string"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SweepSpec, UnreadableOrMalformedFileIsADiagramErrorNamingIt) {
  const std::string missing = test::temp_dir("sweep_spec_missing") + "/none.json";
  try {
    load_sweep(missing);
    FAIL() << "no error for a missing file";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string broken = write_sweep("malformed", "{\"diagram\": \"d.json\",\n  \"seeds\": }");
  try {
    load_sweep(broken);
    FAIL() << "no error for malformed JSON";
  } catch (const DiagramError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(broken), std::string::npos) << message;
    EXPECT_NE(message.find("line 2"), std::string::npos) << message;
  }
}

// `flotilla sweep --seeds N` changes the seed count after the file was checked: expanding
// the cases checks again.
TEST(SweepSpec, ExpandingChecksASeedCountSetAfterLoading) {
  SweepSpec spec = parse("late_seeds", R"({"diagram": "d.json", "parameters": {"seed": [1, 2]}})");
  EXPECT_EQ(expand_cases(spec).size(), 2u);
  spec.seed_count = 3;
  try {
    expand_cases(spec);
    FAIL() << "no error for a swept seed parameter";
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(spec.file + ": /parameters/seed: ", 0), 0u) << e.what();
  }
  spec.seed_parameter = "other";
  spec.seed_count = 600000;  // 2 x 600000 cases
  try {
    expand_cases(spec);
    FAIL() << "no error for too many cases";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(spec.file + ": /: the sweep has more than 1000000 cases"),
              std::string::npos)
        << e.what();
  }
  spec.seed_count = 2;
  const std::vector<SweepCase> cases = expand_cases(spec);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[3].parameters.at(0).second, 2);
  EXPECT_EQ(cases[3].seed, 2);
}

}  // namespace
}  // namespace flotilla::sweep_spec_test
