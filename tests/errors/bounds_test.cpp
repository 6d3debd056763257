// Bounded recursion, expansion and work: a file or a setting that would crash (stack
// overflow), grow without limit or run for ever is refused with exit code 2 and a message
// naming the file, the JSON path (or the option, or the block) and the limit. The large
// inputs are written here into a temporary directory; every command runs under `timeout`
// (a regression fails instead of hanging) and /usr/bin/time, so that its peak memory can
// be asserted where a limit is the point.
#include "framework/io/json_file.hpp"
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::bounds_test {
namespace {

constexpr long kMaxPeakKilobytes = 500 * 1024 * kSanitizerFactor;  // 500 MB

// Exit code 2, every fragment in the message, and under the memory limit.
void expect_refused(const BoundedRun& r, std::initializer_list<std::string> fragments) {
  ASSERT_TRUE(r.result.exited && r.result.exit_code == 2) << r.result.describe();
  EXPECT_TRUE(Mentions(r.result.err, {"flotilla: error:"}));
  EXPECT_TRUE(Mentions(r.result.err, fragments));
  EXPECT_GT(r.peak_kilobytes, 0);
  EXPECT_LT(r.peak_kilobytes, kMaxPeakKilobytes);
}

// A diagram whose Constant takes the value of parameter p0, p0 = p1, ..., p(n-1) = 1.
std::string parameter_chain(int n) {
  std::string params;
  for (int i = 0; i < n; ++i)
    params += "\"p" + std::to_string(i) +
              "\": " + (i + 1 < n ? "\"=p" + std::to_string(i + 1) + "\"" : std::string("1")) +
              ",\n";
  params.pop_back();
  params.pop_back();
  return "{\"parameters\": {" + params +
         "},\n\"blocks\": [{\"name\": \"k\", \"type\": \"Constant\", \"params\": {\"value\": "
         "\"=p0\"}}]}\n";
}

TEST(ErrorsBounds, ParameterChainOf100000IsRefusedNotAStackOverflow) {
  TempDir dir("bounds-chain");
  const std::string file = dir.file("chain.json");
  write_file(file, parameter_chain(100000));
  expect_refused(run_bounded({"check", file}, dir),
                 {file, "/parameters/p0", "chain of more than 1000 parameters"});
}

TEST(ErrorsBounds, ParameterChainOf500StillLoads) {
  TempDir dir("bounds-chain-ok");
  const std::string file = dir.file("chain.json");
  write_file(file, parameter_chain(500));
  EXPECT_NO_THROW(load_diagram(file));
}

// s0.json includes s1.json, ..., s(n-1).json holds a Constant.
void write_nested_subsystems(const TempDir& dir, int n) {
  for (int i = 0; i < n; ++i) {
    const std::string block =
        i + 1 < n
            ? "{\"name\": \"inner\", \"subsystem\": \"s" + std::to_string(i + 1) + ".json\"}"
            : std::string("{\"name\": \"k\", \"type\": \"Constant\", \"params\": {\"value\": 1}}");
    write_file(dir.file("s" + std::to_string(i) + ".json"), "{\"blocks\": [" + block + "]}\n");
  }
}

TEST(ErrorsBounds, ThreeThousandNestedSubsystemFilesAreRefusedNotAStackOverflow) {
  TempDir dir("bounds-nested");
  write_nested_subsystems(dir, 3000);
  expect_refused(run_bounded({"check", dir.file("s0.json")}, dir),
                 {"s100.json", "nested more than 100 files deep", "s0.json"});
}

TEST(ErrorsBounds, NinetyNineNestedSubsystemFilesLoad) {
  TempDir dir("bounds-nested-ok");
  write_nested_subsystems(dir, 100);
  EXPECT_NO_THROW(load_diagram(dir.file("s0.json")));
}

// level0.json has `fanout` instances of level1.json, ..., level<levels>.json a Constant.
void write_fanout(const TempDir& dir, int levels, int fanout) {
  for (int l = 0; l <= levels; ++l) {
    std::string blocks;
    if (l == levels) {
      blocks = "{\"name\": \"k\", \"type\": \"Constant\", \"params\": {\"value\": 1}}";
    } else {
      for (int i = 0; i < fanout; ++i)
        blocks += std::string(i ? ", " : "") + "{\"name\": \"i" + std::to_string(i) +
                  "\", \"subsystem\": \"level" + std::to_string(l + 1) + ".json\"}";
    }
    write_file(dir.file("level" + std::to_string(l) + ".json"), "{\"blocks\": [" + blocks + "]}\n");
  }
}

TEST(ErrorsBounds, TenLevelsOfTenInstancesAreRefusedAtTheBlockLimit) {
  TempDir dir("bounds-fanout");
  write_fanout(dir, 10, 10);  // 10^10 blocks
  expect_refused(run_bounded({"check", dir.file("level0.json"), "--max-blocks", "100000"}, dir),
                 {"level10.json", "/blocks/0", "more than 100000 blocks", "--max-blocks"});
}

TEST(ErrorsBounds, TenLevelsOfTenInstancesAreRefusedAtTheDefaultBlockLimit) {
  TempDir dir("bounds-fanout-default");
  write_fanout(dir, 10, 10);
  // A million blocks are made before the refusal: about a minute on one core, longer on a
  // loaded machine.
  const BoundedRun r = run_bounded({"check", dir.file("level0.json")}, dir, 300);
  ASSERT_TRUE(r.result.exited && r.result.exit_code == 2) << r.result.describe();
  EXPECT_TRUE(Mentions(r.result.err, {"level10.json", "more than 1000000 blocks", "--max-blocks"}));
}

TEST(ErrorsBounds, WideFanOutAtOneLevelIsRefusedAtTheBlockLimit) {
  TempDir dir("bounds-wide");
  write_fanout(dir, 1, 5000);  // 5000 instances of a one-block file
  expect_refused(run_bounded({"check", dir.file("level0.json"), "--max-blocks", "4999"}, dir),
                 {"level1.json", "more than 4999 blocks", "'i4999/k'"});
  const BoundedRun ok =
      run_bounded({"check", dir.file("level0.json"), "--max-blocks", "5000"}, dir);
  EXPECT_EQ(ok.result.exit_code, 0) << ok.result.describe();
}

// --- work and output -------------------------------------------------------------

// A Sine held by a ZeroOrderHold of `hold` and logged, with the solver section `solver`.
std::string held_sine(const std::string& hold, const std::string& solver) {
  return "{\"blocks\": [{\"name\": \"s\", \"type\": \"Sine\", \"params\": {\"amplitude\": 1, "
         "\"frequency\": 1}},\n  {\"name\": \"hold\", \"type\": \"ZeroOrderHold\", \"params\": "
         "{\"sample_time\": " +
         hold +
         "}}],\n \"connections\": [{\"from\": \"s.y\", \"to\": \"hold.u\"}],\n \"log\": "
         "{\"h\": \"hold.y\"},\n \"solver\": " +
         solver + "}\n";
}

BoundedRun run_diagram(const TempDir& dir, const std::string& text,
                       std::vector<std::string> extra = {}) {
  const std::string file = dir.file("d.json");
  write_file(file, text);
  std::vector<std::string> args{"run", file, "--out", dir.file("out")};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_bounded(args, dir);
}

TEST(ErrorsBounds, TinySampleTimeIsRefusedBeforeRunning) {
  TempDir dir("bounds-hits");
  expect_refused(run_diagram(dir, held_sine("1e-300", "{\"t_final\": 70}")),
                 {dir.file("d.json"), "block 'hold'", "/blocks/1",
                  "sample time 1e-300 gives 7e+301 sample hits over [0, 70]", "(--max-hits)"});
  expect_refused(run_diagram(dir, held_sine("1e-6", "{\"t_final\": 1000}")),
                 {"block 'hold'", "sample time 1e-06 gives 1000000001 sample hits over [0, 1000]",
                  "at most 100000000 (--max-hits)"});
  // Raised by the option, lowered too.
  expect_refused(run_diagram(dir, held_sine("0.01", "{\"t_final\": 10}"), {"--max-hits", "100"}),
                 {"sample time 0.01 gives 1001 sample hits", "at most 100 (--max-hits)"});
}

TEST(ErrorsBounds, TinyOffsetAndFarStartAreRefused) {
  TempDir dir("bounds-offset");
  // At t = 1e17, t + 1 == t: the hits of a period of 1 would not advance time.
  expect_refused(
      run_diagram(dir,
                  held_sine("[1, 1e-300]", "{\"t_start\": 1e17, \"t_final\": 1.0000000000001e17}")),
      {"block 'hold'", "sample time 1 is below the resolution of time"});
}

TEST(ErrorsBounds, HugeFinalTimeIsRefusedNamingTheSetting) {
  TempDir dir("bounds-rows");
  const std::string file = dir.file("d.json");
  expect_refused(run_diagram(dir, held_sine("0.1", "{\"t_final\": 1e300}")),
                 {file, "/solver/t_final: 1e+300 gives 1e+302 output rows over [0, 1e+300]",
                  "at most 10000000 (--max-rows)"});
  expect_refused(run_diagram(dir, held_sine("0.1", "{\"t_final\": 10}"), {"--t-final", "1e300"}),
                 {file, "--t-final 1e+300 gives", "(--max-rows)"});
  EXPECT_FALSE(fs::exists(dir.file("out/signals.csv")));
}

TEST(ErrorsBounds, TinyOutputIntervalIsRefusedNamingTheSetting) {
  TempDir dir("bounds-interval");
  const std::string file = dir.file("d.json");
  expect_refused(
      run_diagram(dir, held_sine("0.1", "{\"t_final\": 70, \"output_interval\": 1e-300}")),
      {file,
       "/solver/output_interval: 1e-300 gives 7e+301 output rows over [0, 70]; at most "
       "10000000 (--max-rows)"});
  expect_refused(run_diagram(dir, held_sine("0.1", "{\"t_final\": 70, \"output_interval\": 1e-7}")),
                 {file,
                  "/solver/output_interval: 1e-07 gives 700000001 output rows over [0, 70]; at "
                  "most 10000000 (--max-rows)"});
  expect_refused(run_diagram(dir, held_sine("0.1", "{\"t_final\": 10}"), {"--max-rows", "100"}),
                 {"/solver/t_final: 10 gives 1001 output rows", "at most 100 (--max-rows)"});
}

TEST(ErrorsBounds, WideLoggedIntegratorIsRefusedNotBadAlloc) {
  TempDir dir("bounds-width");
  const std::string text =
      "{\"blocks\": [{\"name\": \"x\", \"type\": \"Integrator\", \"params\": {\"width\": "
      "10000000}}],\n \"connections\": [{\"from\": \"x.y\", \"to\": \"x.u\"}],\n "
      "\"log\": {\"x\": \"x.y\"}, \"solver\": {\"t_final\": 10}}\n";
  const BoundedRun r = run_diagram(dir, text);
  ASSERT_TRUE(r.result.exited && r.result.exit_code == 2) << r.result.describe();
  EXPECT_TRUE(Mentions(r.result.err, {dir.file("d.json"), "/log: 1001 rows x 10000001 columns",
                                      "at most 10000000000 (--max-log-bytes)"}));
  EXPECT_FALSE(Mentions(r.result.err, {"internal error"}));
}

TEST(ErrorsBounds, CompareChecksEveryChoiceBeforeRunning) {
  TempDir dir("bounds-compare");
  const std::string file = dir.file("c.json");
  write_file(file,
             "{\"blocks\": [{\"name\": \"s\", \"type\": \"Sine\", \"params\": {\"amplitude\": 1, "
             "\"frequency\": 1}}],\n \"variants\": {\"v\": {\"default\": \"a\", \"choices\": "
             "{\"a\": {}, \"b\": {}}}},\n \"log\": {\"s\": \"s.y\"}, \"solver\": {\"t_final\": "
             "1e300}}\n");
  const BoundedRun r = run_bounded(
      {"compare", file, "--variant", "v=a,b", "--out", dir.file("out"), "--no-figures"}, dir);
  ASSERT_TRUE(r.result.exited && r.result.exit_code == 2) << r.result.describe();
  EXPECT_TRUE(Mentions(r.result.err, {file, "/solver/t_final: 1e+300 gives", "(--max-rows)"}));
  EXPECT_FALSE(fs::exists(dir.file("out/a/signals.csv")));
}

TEST(ErrorsBounds, SweepWithAHugeFinalTimeIsRefused) {
  TempDir dir("bounds-sweep");
  write_file(dir.file("d.json"), held_sine("0.1", "{\"t_final\": 10}"));
  const std::string sweep = dir.file("sweep.json");
  write_file(sweep, "{\"diagram\": \"d.json\", \"solver\": {\"t_final\": 1e300}}\n");
  const BoundedRun r = run_bounded({"sweep", sweep, "--out", dir.file("out"), "--quiet"}, dir);
  ASSERT_TRUE(r.result.exited && r.result.exit_code == 2) << r.result.describe();
  EXPECT_TRUE(Mentions(r.result.err, {sweep, "the sweep's t_final", "(--max-rows)"}));
}

}  // namespace
}  // namespace flotilla::error_tests::bounds_test
