// The table sources FromFile and TimeSeries (one class, TableSource): linear interpolation
// exact at the knots and midpoints, zero-order hold, jumps at a repeated time, the outside
// options, every time a time event, the CSV file relative to the diagram's folder, runs
// through the Simulator (a zero-order-hold signal integrated exactly), and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "blocks/generic/table_source.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/source_diagram_util.hpp"

namespace flotilla::from_file_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kInf = std::numeric_limits<double>::infinity();

// time 0, 1, 3; two columns.
Json two_column_series(const std::string& interpolation) {
  return {{"time", {0.0, 1.0, 3.0}},
          {"values", {{0.0, 10.0}, {2.0, 20.0}, {-2.0, 0.0}}},
          {"interpolation", interpolation}};
}

// The output at t in the segment the simulator would be in (modes from t, as at the start).
Eigen::VectorXd output_at(BlockHarness& h, double t) {
  h.set_time(t);
  h.initial_modes();
  return h.output(0);
}

TEST(TimeSeries, LinearIsExactAtTheKnotsAndMidpoints) {
  auto block = make_block("TimeSeries", two_column_series("linear"));
  ASSERT_EQ(block->output_ports()[0].width, 2);
  EXPECT_FALSE(block->output_ports()[0].direct_feedthrough());
  BlockHarness h(*block);
  EXPECT_EQ(output_at(h, 0.0), vec({0.0, 10.0}));
  EXPECT_EQ(output_at(h, 0.5), vec({1.0, 15.0}));
  EXPECT_EQ(output_at(h, 1.0), vec({2.0, 20.0}));
  EXPECT_EQ(output_at(h, 2.0), vec({0.0, 10.0}));
  EXPECT_EQ(output_at(h, 2.5), vec({-1.0, 5.0}));
  EXPECT_EQ(output_at(h, 3.0), vec({-2.0, 0.0}));
  // Outside (hold, the default): the first row before, the last after.
  EXPECT_EQ(output_at(h, -7.0), vec({0.0, 10.0}));
  EXPECT_EQ(output_at(h, 1e6), vec({-2.0, 0.0}));
}

// The events as the simulator walks them: the step ending at a knot sees the segment before.
TEST(TimeSeries, EveryTimeIsATimeEvent) {
  auto block = make_block("TimeSeries", two_column_series("zero_order_hold"));
  EXPECT_TRUE(block->has_time_events());
  EXPECT_FALSE(block->has_major_steps());  // outside "hold": nothing to watch
  BlockHarness h(*block);
  h.set_time(-1.0);
  EXPECT_EQ(h.initial_modes(), vec({-1.0}));
  EXPECT_EQ(h.output(0), vec({0.0, 10.0}));
  EXPECT_EQ(h.next_time_event(), 0.0);
  h.set_time(0.0);
  h.time_event();
  EXPECT_EQ(h.next_time_event(), 1.0);
  h.set_time(0.999);
  EXPECT_EQ(h.output(0), vec({0.0, 10.0}));
  h.set_time(1.0);
  EXPECT_EQ(h.output(0), vec({0.0, 10.0}));  // the value before the switch
  h.time_event();
  EXPECT_EQ(h.output(0), vec({2.0, 20.0}));
  EXPECT_EQ(h.next_time_event(), 3.0);
  h.set_time(3.0);
  h.time_event();
  EXPECT_EQ(h.output(0), vec({-2.0, 0.0}));
  EXPECT_EQ(h.next_time_event(), kInf);
  // Started between knots, the next event is the next knot.
  h.set_time(2.9);
  h.initial_modes();
  EXPECT_EQ(h.output(0), vec({2.0, 20.0}));
  EXPECT_EQ(h.next_time_event(), 3.0);
}

// A time given twice is a jump: the left limit before it, the second value from it on.
TEST(TimeSeries, ARepeatedTimeIsAJump) {
  auto block =
      make_block("TimeSeries", {{"time", {0.0, 1.0, 1.0, 2.0}}, {"values", {0.0, 1.0, 5.0, 6.0}}});
  BlockHarness h(*block);
  EXPECT_EQ(output_at(h, 0.5), vec({0.5}));
  h.set_time(0.0);
  h.initial_modes();
  EXPECT_EQ(h.next_time_event(), 1.0);
  h.set_time(1.0);
  EXPECT_EQ(h.output(0), vec({1.0}));  // the left limit
  h.time_event();
  EXPECT_EQ(h.modes(), vec({2.0}));
  EXPECT_EQ(h.output(0), vec({5.0}));
  EXPECT_EQ(h.next_time_event(), 2.0);
  EXPECT_EQ(output_at(h, 1.5), vec({5.5}));
  EXPECT_EQ(output_at(h, 1.0), vec({5.0}));  // starting at the jump: after it
}

TEST(TimeSeries, ASingleSampleIsConstant) {
  auto block = make_block("TimeSeries", {{"time", {2.0}}, {"values", {{4.0, 5.0}}}});
  BlockHarness h(*block);
  EXPECT_EQ(output_at(h, 0.0), vec({4.0, 5.0}));
  EXPECT_EQ(h.next_time_event(), 2.0);
  EXPECT_EQ(output_at(h, 9.0), vec({4.0, 5.0}));
  EXPECT_EQ(h.next_time_event(), kInf);
}

TEST(TimeSeries, OutsideErrorFailsAtAMajorStepOutsideTheTimes) {
  Json params = two_column_series("linear");
  params["outside"] = "error";
  auto block = make_block("TimeSeries", params);
  EXPECT_TRUE(block->has_major_steps());
  BlockHarness h(*block);
  for (double t : {0.0, 1.5, 3.0}) {
    h.set_time(t);
    h.initial_modes();
    EXPECT_NO_THROW(h.major_step()) << t;
  }
  h.set_time(-0.5);
  h.initial_modes();
  try {
    h.major_step();
    ADD_FAILURE() << "no error before the first time";
  } catch (const SolverError& e) {
    EXPECT_EQ(e.time(), -0.5);
    EXPECT_NE(std::string(e.what()).find("t = -0.5 is before the first time 0 of the time series "
                                         "(outside = \"error\")"),
              std::string::npos)
        << e.what();
  }
  h.set_time(3.25);
  h.initial_modes();
  EXPECT_THROW(h.major_step(), SolverError);
}

TEST(TimeSeries, RejectsBadParameters) {
  const Json t = {0.0, 1.0};
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"values", {1.0}}}), "missing parameter 'time'");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", Json::array()}, {"values", {1.0}}}),
                       "/time: expected a non-empty array of times");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", 1.0}, {"values", {1.0}}}),
                       "/time: expected a non-empty array of times, got 1.0");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", t}, {"values", {1.0}}}),
                       "/values: expected an array of 2 values or rows (one per time), got 1 ");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", t}, {"values", {{1.0}, 2.0}}}),
                       "/values/1: expected a row of 1 numbers, got 2.0");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", t}, {"values", {1.0, {2.0}}}}),
                       "/values/1: expected a number (as every entry before it)");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", t}, {"values", {{1.0, 2.0}, {2.0}}}}),
                       "/values/1: expected a row of 2 numbers, got [2.0]");
  EXPECT_DIAGRAM_ERROR(
      make_block("TimeSeries", {{"time", t}, {"values", {{1.0, "x"}, {2.0, 3.0}}}}),
      "/values/0/1: expected a number, got \"x\"");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", t}, {"values", {Json::array(), {}}}}),
                       "/values/0: expected a non-empty row of numbers");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", {0.0, "1"}}, {"values", {1.0, 2.0}}}),
                       "/time/1: expected a number, got \"1\"");
  EXPECT_DIAGRAM_ERROR(make_block("TimeSeries", {{"time", {0.0, 2.0, 1.0}}, {"values", {1, 2, 3}}}),
                       "test.json: /blocks/0/params/time/2: the times must not decrease, got 1 "
                       "after 2");
  EXPECT_DIAGRAM_ERROR(
      make_block("TimeSeries", {{"time", {0.0, 1.0, 1.0, 1.0}}, {"values", {1, 2, 3, 4}}}),
      "/time/3: the time 1 appears three times");
  EXPECT_DIAGRAM_ERROR(
      make_block("TimeSeries", {{"time", {1.0, 1.0 + 1e-13}}, {"values", {1, 2}}}),
      "/time/1: the time 1.0000000000001 is within 1e-12 (relative) of 1, closer than the "
      "simulator separates two time events");
  EXPECT_DIAGRAM_ERROR(
      make_block("TimeSeries", {{"time", t}, {"values", {1.0, 2.0}}, {"interpolation", "cubic"}}),
      "/interpolation: expected \"linear\" or \"zero_order_hold\", got \"cubic\"");
  EXPECT_DIAGRAM_ERROR(
      make_block("TimeSeries", {{"time", t}, {"values", {1.0, 2.0}}, {"outside", "extrapolate"}}),
      "/outside: expected \"hold\" or \"error\", got \"extrapolate\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("TimeSeries", (Json{{"time", t}, {"values", {1.0, 2.0}}}));
}

TEST(TableSource, RejectsNonFiniteData) {
  const auto where = [](std::size_t row, int column) {
    return "row " + std::to_string(row) + " column " + std::to_string(column);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DIAGRAM_ERROR(blocks::check_table({{0.0, kInf}, {1.0, 2.0}, 1}, where),
                       "row 1 column -1: expected a finite time, got inf");
  EXPECT_DIAGRAM_ERROR(blocks::check_table({{0.0, 1.0}, {1.0, 2.0, 3.0, nan}, 2}, where),
                       "row 1 column 1: expected a finite value, got nan");
  EXPECT_DIAGRAM_ERROR(blocks::check_table({{}, {}, 1}, where),
                       "row 0 column -1: no data (at least one time is needed)");
}

// ---- FromFile ----

constexpr const char* kCsv =
    "time,a,b\n"
    "0,1,10\n"
    "0.5,-2,20\n"
    "1.25,0.5,30\n"
    "2,3,40\n";

class FromFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("from_file");
    csv_ = testing::write_text(dir_, "data.csv", kCsv);
  }
  // A FromFile block made with `params` and file = `file`.
  std::unique_ptr<Block> make(Json params, const std::string& file) {
    params["file"] = file;
    return make_block("FromFile", params);
  }
  std::string dir_;
  std::string csv_;
};

TEST_F(FromFile, ColumnsByNameInterpolated) {
  auto block = make({{"columns", {"b", "a"}}}, csv_);
  ASSERT_EQ(block->output_ports()[0].width, 2);
  BlockHarness h(*block);
  EXPECT_EQ(output_at(h, 0.0), vec({10.0, 1.0}));
  EXPECT_EQ(output_at(h, 0.25), vec({15.0, -0.5}));
  EXPECT_EQ(output_at(h, 0.875), vec({25.0, -0.75}));
  EXPECT_EQ(output_at(h, 2.0), vec({40.0, 3.0}));
  EXPECT_EQ(output_at(h, 5.0), vec({40.0, 3.0}));
  // Default: every column but the time, in the file's order; one name as a string.
  EXPECT_EQ(make(Json::object(), csv_)->output_ports()[0].width, 2);
  auto only_a = make({{"columns", "a"}, {"interpolation", "zero_order_hold"}}, csv_);
  BlockHarness ha(*only_a);
  EXPECT_EQ(output_at(ha, 1.0), vec({-2.0}));
  EXPECT_EQ(output_at(ha, 1.25), vec({0.5}));
}

TEST_F(FromFile, AnotherTimeColumn) {
  const std::string path = testing::write_text(dir_, "t.csv", "x, seconds\r\n5, 0\r\n7, 1\r\n\r\n");
  auto block = make({{"time_column", "seconds"}}, path);  // blanks and CRLF: accepted
  BlockHarness h(*block);
  EXPECT_EQ(output_at(h, 0.5), vec({6.0}));
  EXPECT_EQ(h.next_time_event(), 1.0);
}

TEST_F(FromFile, NextTimeEventsAreTheFileTimes) {
  auto block = make({{"interpolation", "zero_order_hold"}}, csv_);
  BlockHarness h(*block);
  h.set_time(0.0);
  h.initial_modes();
  std::vector<double> events;
  for (double t = h.next_time_event(); std::isfinite(t); t = h.next_time_event()) {
    events.push_back(t);
    h.set_time(t);
    h.time_event();
  }
  EXPECT_EQ(events, (std::vector<double>{0.5, 1.25, 2.0}));
}

TEST_F(FromFile, RejectsBadFilesNamingFileRowAndColumn) {
  const auto bad = [&](const std::string& name, const std::string& text) {
    return testing::write_text(dir_, name, text);
  };
  EXPECT_DIAGRAM_ERROR(make_block("FromFile", Json::object()), "missing parameter 'file'");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), ""), "/file: expected a file name, got an empty");
  EXPECT_DIAGRAM_ERROR(
      make(Json::object(), dir_ + "/none.csv"),
      "/file: " + dir_ + "/none.csv: cannot read the CSV file: the path does not exist");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), dir_), "is a directory");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("empty.csv", "")), "empty file, expected a header");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("head.csv", "time,a\n")),
                       "head.csv: data row 1, column 'time': no data");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("text.csv", "time,a\n0,1\n1,x\n")),
                       "text.csv: line 3: expected a number in column 'a'");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("short.csv", "time,a\n0,1\n1\n")),
                       "short.csv: line 3: 1 values for 2 columns");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("long.csv", "time,a\n0,1,2\n")),
                       "long.csv: line 2: more values than the 2 columns of the header");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("nan.csv", "time,a\n0,1\n1,nan\n")),
                       "nan.csv: data row 2, column 'a': expected a finite value, got nan");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("inf.csv", "time,a\n0,1\ninf,2\n")),
                       "inf.csv: data row 2, column 'time': expected a finite time, got inf");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("back.csv", "time,a\n0,1\n2,1\n1,1\n")),
                       "back.csv: data row 3, column 'time': the times must not decrease");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("twice.csv", "time,a,a\n0,1,2\n")),
                       "twice.csv: two columns are named 'a'");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("notime.csv", "t,a\n0,1\n")),
                       "/time_column: the file " + dir_ +
                           "/notime.csv has no column 'time' (its columns: 't', 'a')");
  EXPECT_DIAGRAM_ERROR(make(Json::object(), bad("only.csv", "time\n0\n")),
                       "only.csv: has no column besides the time column 'time'");
  EXPECT_DIAGRAM_ERROR(make({{"columns", {"a", "c"}}}, csv_),
                       "/columns: the file " + csv_ + " has no column 'c'");
  EXPECT_DIAGRAM_ERROR(make({{"columns", Json::array()}}, csv_),
                       "/columns: expected a non-empty array of column names");
  EXPECT_DIAGRAM_ERROR(make({{"columns", {"a", 2}}}, csv_),
                       "/columns/1: expected a column name (a string), got 2");
  EXPECT_DIAGRAM_ERROR(make({{"interpolation", "spline"}}, csv_), "/interpolation: expected");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("FromFile", (Json{{"file", csv_}}));
}

// A diagram next to its CSV file: "file" is relative to the diagram's folder (the test's
// working directory is elsewhere), and a zero-order-hold signal integrates exactly: the
// integrator stops at every switching time.
TEST_F(FromFile, RelativeToTheDiagramAndIntegratedExactly) {
  std::filesystem::create_directories(dir_ + "/data");
  testing::write_text(dir_, "data/steps.csv", "time,u\n0,1\n0.3,-2\n0.7,0.5\n1.5,3\n1.5,-1\n2,4\n");
  const std::string diagram = testing::write_text(dir_, "steps.json", R"({
    "blocks": [
      {"name": "src", "type": "FromFile",
       "params": {"file": "data/steps.csv", "interpolation": "zero_order_hold"}},
      {"name": "int", "type": "Integrator"}
    ],
    "connections": [{"from": "src.y", "to": "int.u"}],
    "log": {"u": "src.y", "x": "int.y"},
    "solver": {"t_final": 2.5}
  })");
  const testing::DiagramRun r = testing::run_diagram_file(diagram);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // 0.3 * 1 + 0.4 * (-2) + 0.8 * 0.5 + 0.5 * (-1) + 0.5 * 4 (the jump at 1.5 passes the 3).
  const double exact = 0.3 - 0.8 + 0.4 - 0.5 + 2.0;
  EXPECT_NEAR(r.last("x"), exact, 1e-12);
  EXPECT_EQ(r.last("u"), 4.0);
  EXPECT_EQ(r.result.stats.time_events, 4);  // 0.3, 0.7, 1.5 (the pair at once) and 2
}

TEST_F(FromFile, LinearSignalIntegratedAccurately) {
  const std::string diagram = testing::write_text(dir_, "ramp.json", R"({
    "blocks": [
      {"name": "src", "type": "FromFile", "params": {"file": "data.csv", "columns": "a"}},
      {"name": "int", "type": "Integrator"}
    ],
    "connections": [{"from": "src.y", "to": "int.u"}],
    "log": {"x": "int.y"},
    "solver": {"t_final": 3.0, "rtol": 1e-10, "atol": 1e-12}
  })");
  const testing::DiagramRun r = testing::run_diagram_file(diagram);
  ASSERT_EQ(r.result.status, RunResult::Status::kCompleted) << r.result.message;
  // Trapezoids on the knots, then the last value held for 1 s.
  const double exact =
      0.5 * (1.0 - 2.0) / 2.0 + 0.75 * (-2.0 + 0.5) / 2.0 + 0.75 * (0.5 + 3.0) / 2.0 + 1.0 * 3.0;
  EXPECT_NEAR(r.last("x"), exact, 1e-9);
}

TEST_F(FromFile, OutsideErrorFailsTheRunNamingTheBlock) {
  const std::string diagram = testing::write_text(dir_, "outside.json", R"({
    "blocks": [
      {"name": "src", "type": "FromFile", "params": {"file": "data.csv", "outside": "error"}},
      {"name": "int", "type": "Integrator", "params": {"width": 2}}
    ],
    "connections": [{"from": "src.y", "to": "int.u"}],
    "log": {"x": "int.y"},
    "solver": {"t_final": 3.0}
  })");
  const testing::DiagramRun r = testing::run_diagram_file(diagram);
  EXPECT_EQ(r.result.status, RunResult::Status::kFailed);
  EXPECT_NE(r.result.message.find("block 'src' failed the run: t = "), std::string::npos)
      << r.result.message;
  EXPECT_NE(r.result.message.find(" is after the last time 2 of " + dir_ + "/data.csv"),
            std::string::npos)
      << r.result.message;
  EXPECT_GT(r.result.end_time, 2.0);
  EXPECT_LE(r.result.end_time, 3.0);
  // Up to the last time, the same run completes.
  const std::string up_to_end = testing::write_text(
      dir_, "inside.json",
      test::read_file(diagram).replace(test::read_file(diagram).find("3.0}"), 4, "2.0}"));
  const testing::DiagramRun inside = testing::run_diagram_file(up_to_end);
  EXPECT_EQ(inside.result.status, RunResult::Status::kCompleted) << inside.result.message;
}

}  // namespace
}  // namespace flotilla::from_file_test
