// Metrics from a log, against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/studies/metrics.hpp"

namespace flotilla::metrics_test {
namespace {

CsvTable table() {
  CsvTable t;
  t.header = {"time", "a", "b", "c"};
  t.columns = {{0, 1, 2, 3, 4}, {1, -3, 2, 0, 5}, {1, 1, 1, 1, 1}, {0, 3, 4, 0, 0}};
  return t;
}

Json compute(const std::string& spec_json) {
  return compute_metrics(
      parse_metrics(Json::parse(spec_json), SourceLocation{"test.json", "/metrics"}), table());
}

TEST(Metrics, SingleColumnOperations) {
  const Json m = compute(R"({
    "final": {"op": "final", "column": "a"}, "max": {"op": "max", "column": "a"},
    "min": {"op": "min", "column": "a"}, "max_abs": {"op": "max_abs", "column": "a"},
    "mean": {"op": "mean", "column": "a"}, "rms": {"op": "rms", "column": "a"},
    "tv": {"op": "total_variation", "column": "a"}})");
  EXPECT_EQ(m["final"], 5.0);
  EXPECT_EQ(m["max"], 5.0);
  EXPECT_EQ(m["min"], -3.0);
  EXPECT_EQ(m["max_abs"], 5.0);
  EXPECT_DOUBLE_EQ(m["mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["rms"].get<double>(), std::sqrt((1 + 9 + 4 + 0 + 25) / 5.0));
  EXPECT_DOUBLE_EQ(m["tv"].get<double>(), 4 + 5 + 2 + 5);
}

TEST(Metrics, GroupsAndLists) {
  const Json m = compute(R"({
    "peaks": {"op": "max_abs", "columns": [["a", "c"], "b"]},
    "tv": {"op": "total_variation", "columns": [["a", "c"]]},
    "err": {"op": "rms_error", "column": ["a", "b"]},
    "norm": {"op": "rms_norm", "column": ["a", "c"]}})");
  EXPECT_EQ(m["peaks"], Json::parse("[[5.0, 4.0], 1.0]"));
  EXPECT_DOUBLE_EQ(m["tv"][0].get<double>(), 16.0 + (3 + 1 + 4 + 0));
  EXPECT_DOUBLE_EQ(m["err"].get<double>(), std::sqrt((0 + 16 + 1 + 1 + 16) / 5.0));
  EXPECT_DOUBLE_EQ(m["norm"].get<double>(), std::sqrt((1 + 18 + 20 + 0 + 25) / 5.0));
}

TEST(Metrics, TimeWindows) {
  const Json m = compute(R"({
    "last2": {"op": "max", "column": "a", "last": 2},
    "from_to": {"op": "min", "column": "a", "from": 1.5, "to": 3},
    "tv_last1": {"op": "total_variation", "column": "a", "last": 1}})");
  EXPECT_EQ(m["last2"], 5.0);     // rows t = 2, 3, 4
  EXPECT_EQ(m["from_to"], 0.0);   // rows t = 2, 3
  EXPECT_EQ(m["tv_last1"], 5.0);  // rows t = 3, 4
  EXPECT_THROW(compute(R"({"x": {"op": "max", "column": "a", "from": 10}})"), Error);
}

TEST(Metrics, BadSpecificationsNameThePath) {
  auto message = [](const std::string& spec) {
    try {
      parse_metrics(Json::parse(spec), SourceLocation{"test.json", "/metrics"});
    } catch (const DiagramError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"m": {"op": "median", "column": "a"}})")
                .find("test.json: /metrics/m/op: unknown operation 'median'"),
            std::string::npos);
  EXPECT_NE(message(R"({"m": {"op": "max"}})").find("exactly one of"), std::string::npos);
  EXPECT_NE(message(R"({"m": {"op": "rms_error", "column": ["a"]}})").find("group of two"),
            std::string::npos);
  EXPECT_NE(message(R"({"m": {"op": "max", "column": "a", "last": 1, "from": 0}})")
                .find("exclude each other"),
            std::string::npos);
  EXPECT_NE(message(R"({"m": {"op": "max", "column": "a", "colour": 1}})")
                .find("/metrics/m/colour: unknown key"),
            std::string::npos);
  EXPECT_THROW(compute(R"({"m": {"op": "max", "column": "zz"}})"), Error);
}

}  // namespace
}  // namespace flotilla::metrics_test
