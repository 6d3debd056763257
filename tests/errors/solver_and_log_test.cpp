// Bad solver settings and sample times, and log entries that name no signal.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::solver_and_log_test {
namespace {

TEST(ErrorsSolver, NegativeRtol) {
  const auto path = bad("solver/rtol_negative.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, ": /solver", "rtol must be a positive number"}));
}

TEST(ErrorsSolver, SolverErrorsNameTheKeyAndTheValueAsWritten) {
  const auto path = bad("solver/rtol_tiny_negative.json");
  const std::string message = load_error(path);
  EXPECT_TRUE(Mentions(message, {path, ": /solver/rtol", "positive"}));
  EXPECT_EQ(message.find("0.000000"), std::string::npos) << message;
}

TEST(ErrorsSolver, ZeroAtol) {
  const auto path = bad("solver/atol_zero.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, ": /solver", "atol must be a positive number"}));
}

TEST(ErrorsSolver, NegativeOutputInterval) {
  const auto path = bad("solver/output_interval_negative.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, ": /solver", "output_interval must be a positive number"}));
}

TEST(ErrorsSolver, FinalTimeEqualToStartTime) {
  const auto path = bad("solver/t_final_equals_t_start.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, ": /solver", "t_final must be", "greater than t_start"}));
}

TEST(ErrorsSolver, FinalTimeBeforeStartTime) {
  const auto path = bad("solver/t_final_before_t_start.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, ": /solver", "t_final must be", "greater than t_start"}));
}

TEST(ErrorsSolver, UnknownMethodListsTheMethods) {
  const auto path = bad("solver/unknown_method.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/solver/method: ", "unknown solver method 'euler'",
                                          "expected bdf, adams or rk4"}));
}

TEST(ErrorsSolver, MethodNotAString) {
  const auto path = bad("solver/method_not_string.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/solver/method: ", "expected a string"}));
}

TEST(ErrorsSolver, RtolNotANumber) {
  const auto path = bad("solver/rtol_not_number.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/solver/rtol: ", "expected a number", "\"tight\""}));
}

TEST(ErrorsSolver, ZeroSamplePeriod) {
  const auto path = bad("solver/zoh_period_zero.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/1/params/sample_time: ", "sample period must be positive"}));
}

TEST(ErrorsSolver, NegativeSamplePeriod) {
  const auto path = bad("solver/zoh_period_negative.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/sample_time: ",
                                          "sample period must be positive", "[-0.1,0]"}));
}

TEST(ErrorsSolver, SampleOffsetNotLessThanThePeriod) {
  const auto path = bad("solver/zoh_offset_not_less_than_period.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/sample_time: ",
                                          "0 <= offset < period", "[0.1,0.1]"}));
}

TEST(ErrorsLog, UnknownSignalNamesTheColumn) {
  const auto path = bad("log/unknown_signal.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/log/x: ", "'gain.y'", "no block 'gain'"}));
}

TEST(ErrorsLog, UnknownPortListsTheOutputs) {
  const auto path = bad("log/unknown_port.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/log/out: ", "'g.out'", "no output 'out'", "its outputs: y"}));
}

TEST(ErrorsLog, IndexOutOfRange) {
  const auto path = bad("log/index_out_of_range.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/log/out: ", "'g.y[2]'", "out of range", "width 2"}));
}

}  // namespace
}  // namespace flotilla::error_tests::solver_and_log_test
