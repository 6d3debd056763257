// A diagram's "conditions" (framework/io/conditions.hpp): evaluated per instance at load,
// against hand-computed values; strict ones refuse the diagram; malformed ones are located;
// `check` and `run` print them and run.json records them; the paper's Theorem 1 and 2
// conditions on the vessel subsystem.
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "framework/engine/error.hpp"
#include "framework/io/expression.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::conditions_test {
namespace {

namespace fs = std::filesystem;

// A one-block diagram with these parameters and conditions.
std::string with_conditions(const std::string& parameters, const std::string& conditions) {
  return R"({"parameters": )" + parameters +
         R"(, "blocks": [{"name": "c", "type": "Constant", "params": {"value": 1}}],
            "log": {"y": "c.y"}, "conditions": )" +
         conditions + "}";
}

LoadedDiagram load_text(const std::string& text) {
  return load_diagram_text(text, "mem/conditions.json");
}

TEST(Conditions, AreEvaluatedAgainstTheirComparison) {
  const LoadedDiagram d = load_text(with_conditions(R"({"a": 2, "b": [1, 5, 3]})", R"([
      {"name": "gap", "expression": "=min(b[0], b[1], b[2]) - a/2", "must_be": "> 0",
       "source": "eq1"},
      {"name": "gap_or_zero", "expression": "=min(b[0], b[1], b[2]) - a/2", "must_be": ">= 0"},
      {"name": "top", "expression": "=max(b[0], b[1], b[2]) + 0", "must_be": "<= 5"},
      {"name": "below_top", "expression": "=max(b[0], b[1], b[2]) + 0", "must_be": "< 5"},
      {"name": "number", "expression": -1.5, "must_be": " < -1 "}])"));
  ASSERT_EQ(d.conditions.size(), 5u);
  const auto& c = d.conditions;
  EXPECT_EQ(c[0].name, "gap");
  EXPECT_EQ(c[0].value, 0.0);  // 1 - 2/2
  EXPECT_FALSE(c[0].holds);    // 0 > 0 is false
  EXPECT_EQ(c[0].source, "eq1");
  EXPECT_EQ(c[0].origin, "mem/conditions.json: /conditions/0");
  EXPECT_TRUE(c[1].holds);  // 0 >= 0
  EXPECT_EQ(c[2].value, 5.0);
  EXPECT_TRUE(c[2].holds);
  EXPECT_FALSE(c[3].holds);
  EXPECT_EQ(c[4].value, -1.5);
  EXPECT_TRUE(c[4].holds);
  EXPECT_EQ(c[4].must_be, "< -1");
}

TEST(Conditions, AStrictConditionThatFailsRefusesTheDiagram) {
  try {
    load_text(with_conditions(R"({"k": 1})", R"([
        {"name": "ok", "expression": "=k", "must_be": "> 0", "strict": true},
        {"name": "big_k", "expression": "=k - 10", "must_be": ">= 0", "strict": true,
         "source": "eq9"}])"));
    FAIL() << "no error";
  } catch (const DiagramError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mem/conditions.json: /conditions/1: the strict condition 'big_k' "
                        "fails: -9 is not >= 0 (eq9)"),
              std::string::npos)
        << what;
  }
  // Not strict: the same condition only fails.
  const LoadedDiagram d =
      load_text(with_conditions(R"({"k": 1})", R"([{"name": "big_k", "expression": "=k - 10",
                                           "must_be": ">= 0"}])"));
  EXPECT_FALSE(d.conditions.at(0).holds);
}

TEST(Conditions, MalformedEntriesAreLocated) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"name": "x"})", "/conditions"},
      {R"([{"expression": "=1", "must_be": "> 0"}])", "/conditions/0"},
      {R"([{"name": "x", "expression": "=1", "must_be": "=> 0"}])", "/conditions/0/must_be"},
      {R"([{"name": "x", "expression": "=1", "must_be": "> zero"}])", "/conditions/0/must_be"},
      {R"([{"name": "x", "expression": "=1", "must_be": "> 0 and more"}])",
       "/conditions/0/must_be"},
      {R"([{"name": "x", "expression": "=v", "must_be": "> 0"}])", "/conditions/0/expression"},
      {R"([{"name": "x", "expression": [1], "must_be": "> 0"}])", "/conditions/0/expression"},
      {R"([{"name": "x", "expression": "=nope", "must_be": "> 0"}])", "nope"},
      {R"([{"name": "x", "expression": "=1", "must_be": "> 0", "strict": 1}])",
       "/conditions/0/strict"},
      {R"([{"name": "x", "expression": "=1", "must_be": "> 0", "colour": "red"}])", "colour"},
  };
  for (const auto& [conditions, expected] : cases) {
    try {
      load_text(with_conditions(R"({"v": [1, 2]})", conditions));
      ADD_FAILURE() << "no error for " << conditions;
    } catch (const DiagramError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << conditions << " -> " << e.what();
    }
  }
}

TEST(Conditions, MinAndMaxTakeTwoOrMoreArguments) {
  const NameLookup none = [](const std::string& n) -> Json { throw DiagramError("unknown " + n); };
  EXPECT_EQ(evaluate_expression("min(3, 1, 2)", none), 1.0);
  EXPECT_EQ(evaluate_expression("max(3, 1, 7, -2)", none), 7.0);
  EXPECT_EQ(evaluate_expression("min(3, 1)", none), 1.0);
  EXPECT_THROW(evaluate_expression("min(3)", none), DiagramError);
}

TEST(Conditions, ThePapersVesselConditionsHoldOrFailAsTheGainsSay) {
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/paper/formation.json");
  ASSERT_EQ(d.conditions.size(), 15u);  // three per vessel
  for (int i = 1; i <= 5; ++i) {
    const std::string v = "vessel" + std::to_string(i) + "/";
    const auto& k11 = d.conditions[3 * (i - 1)];
    const auto& k12 = d.conditions[3 * (i - 1) + 1];
    const auto& k26 = d.conditions[3 * (i - 1) + 2];
    EXPECT_EQ(k11.name, v + "kappa_i11");
    EXPECT_DOUBLE_EQ(k11.value, 2.0 - 3.0 * 1.0 / 2.0);  // lambda_min(k_i1) - 3 a_id / 2
    EXPECT_TRUE(k11.holds);
    EXPECT_EQ(k12.name, v + "kappa_i12");
    // lambda_min(k_i2) - (a_id + 1) / 2 - lambda_max(h_i1) / 2 = 13.8 - 1 - 338
    EXPECT_DOUBLE_EQ(k12.value, 13.8 - 1.0 - 676.0 / 2.0);
    EXPECT_FALSE(k12.holds);
    EXPECT_EQ(k26.name, v + "kappa_i26");
    EXPECT_DOUBLE_EQ(k26.value, 0.0002 / 2.0 - 1.0 / (2.0 * 10000.0));  // (57)
    EXPECT_TRUE(k26.holds);
  }
}

TEST(Conditions, CheckAndRunPrintThemAndRunJsonRecordsThem) {
  static std::atomic<int> counter{0};
  const fs::path dir =
      fs::temp_directory_path() /
      ("flotilla-conditions-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::create_directories(dir);
  const std::string file = (dir / "c.json").string();
  std::ofstream(file) << with_conditions(
      R"({"k": 3})", R"([{"name": "k_positive", "expression": "=k", "must_be": "> 0"},
                         {"name": "k_large", "expression": "=k - 5", "must_be": "> 0",
                          "source": "eq7"}])");
  const auto checked = test::run_flotilla("check " + file);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_NE(checked.out.find("conditions:\n  k_positive"), std::string::npos) << checked.out;
  EXPECT_NE(checked.out.find("  k_large               -2  must be > 0  FAILS  eq7\n"),
            std::string::npos)
      << checked.out;
  EXPECT_NE(checked.err.find("warning: 1 of 2 conditions fail (not strict, so the diagram "
                             "runs): k_large"),
            std::string::npos)
      << checked.err;
  const std::string out = (dir / "out").string();
  const auto ran = test::run_flotilla("run " + file + " --out " + out);
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_NE(ran.out.find("k_positive"), std::string::npos) << ran.out;
  const Json report = Json::parse(test::read_file(out + "/run.json"));
  EXPECT_EQ(report["conditions"]["k_large"]["value"], -2.0);
  EXPECT_EQ(report["conditions"]["k_large"]["holds"], false);
  EXPECT_EQ(report["conditions"]["k_positive"]["holds"], true);
  EXPECT_EQ(report["conditions"]["k_large"]["must_be"], "> 0");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flotilla::conditions_test
