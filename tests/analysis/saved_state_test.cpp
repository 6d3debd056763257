// `flotilla run --save-state FILE` and `flotilla linearize --state FILE`: the saved state is
// the run's final one, exactly (the same linearization as --at T, a sampled-data loop's
// discrete state included), and a file that does not fit the diagram is refused by path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "framework/engine/error.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/io/run_output.hpp"
#include "framework/studies/saved_state.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::saved_state_test {
namespace {

using nlohmann::json;

json point_of(const std::string& directory) {
  return json::parse(test::read_file(directory + "/linearization.json"))["points"][0];
}

TEST(SavedState, LinearizingASavedStateEqualsLinearizingAtItsTime) {
  for (const std::string name : {"mass_spring_damper", "sampled_data_loop"}) {
    const std::string diagram = test::source_dir() + "/diagrams/examples/" + name + ".json";
    const std::string dir = test::temp_dir("saved_state_" + name);
    const auto ran = test::run_flotilla("run " + diagram + " --t-final 2.53 --out " + dir +
                                        "/run --save-state " + dir + "/state.json");
    ASSERT_EQ(ran.exit_code, 0) << ran.err;
    EXPECT_NE(ran.out.find("(the state at t = 2.53)"), std::string::npos) << ran.out;
    const json saved = json::parse(test::read_file(dir + "/state.json"));
    EXPECT_EQ(saved["time"], 2.53);
    const auto from_state = test::run_flotilla("linearize " + diagram + " --state " + dir +
                                               "/state.json --out " + dir + "/a");
    ASSERT_EQ(from_state.exit_code, 0) << from_state.err;
    ASSERT_EQ(
        test::run_flotilla("linearize " + diagram + " --at 2.53 --out " + dir + "/b").exit_code, 0);
    const json a = point_of(dir + "/a");
    const json b = point_of(dir + "/b");
    EXPECT_EQ(a["time"], b["time"]) << name;
    EXPECT_EQ(a["state"], b["state"]) << name;  // the same doubles
    EXPECT_EQ(a["A"], b["A"]) << name;
    EXPECT_EQ(a["spectrum"], b["spectrum"]) << name;
  }
}

TEST(SavedState, TheSampledDataLoopSavesItsDiscreteState) {
  const std::string diagram = test::source_dir() + "/diagrams/examples/sampled_data_loop.json";
  const std::string dir = test::temp_dir("saved_state_discrete");
  ASSERT_EQ(test::run_flotilla("run " + diagram + " --t-final 1 --out " + dir +
                               "/run --save-state " + dir + "/state.json")
                .exit_code,
            0);
  const LoadedDiagram d = load_diagram(diagram);
  const SavedState s = read_saved_state(dir + "/state.json", d.system);
  EXPECT_EQ(s.time, 1.0);
  EXPECT_EQ(s.continuous.size(), 1u);
  EXPECT_EQ(s.discrete.size(), 1u);
  // The continuous state equals the last row of the run's log, bit for bit.
  const auto csv = test::read_csv(dir + "/run/signals.csv");
  bool found = false;
  for (const auto& [column, values] : csv.columns)
    found = found || (column != "time" && values.back() == s.continuous[0]);
  EXPECT_TRUE(found);
}

std::string refusal(const std::string& text) {
  const std::string dir = test::temp_dir("saved_state_bad");
  write_file(dir + "/state.json", text);
  const LoadedDiagram d =
      load_diagram(test::source_dir() + "/diagrams/examples/mass_spring_damper.json");
  try {
    read_saved_state(dir + "/state.json", d.system);
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SavedState, AFileThatDoesNotFitTheDiagramIsRefusedByPath) {
  const std::string modes = R"("discrete": {}, "modes": {"force": [1]})";
  EXPECT_NE(refusal("[1, 2]").find("expected an object: a state saved by flotilla run"),
            std::string::npos);
  EXPECT_NE(refusal("{").find("state.json"), std::string::npos);
  EXPECT_NE(refusal(R"({"time": 1, "continuous": {}, )" + modes + "}")
                .find("/continuous: missing block 'plant/dynamics' (2 continuous values)"),
            std::string::npos)
      << refusal(R"({"time": 1, "continuous": {}, )" + modes + "}");
  EXPECT_NE(refusal(R"({"time": 1, "continuous": {"plant/dynamics": [1]}, )" + modes + "}")
                .find("/continuous/plant~1dynamics: expected an array of 2 numbers"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"time": 1, "continuous": {"plant/dynamics": [1, "x"]}, )" + modes + "}")
                .find("/continuous/plant~1dynamics/1: expected a finite number"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"time": 1, "continuous": {"plant/dynamics": [1, 2], "ghost": [1]}, )" +
                    modes + "}")
                .find("/continuous/ghost: the diagram has no block 'ghost'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"continuous": {}, "discrete": {}, "modes": {}})").find("/time"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"time": 1, "continuous": {"plant/dynamics": [1, 2]}, "discrete": {}})")
                .find("missing \"modes\""),
            std::string::npos);
  EXPECT_NE(refusal(R"({"time": 1, "extra": 2})").find("extra"), std::string::npos);
  EXPECT_EQ(refusal(R"({"time": 1, "continuous": {"plant/dynamics": [1, 2]}, )" + modes + "}"),
            "(no error)");
}

TEST(SavedState, TheCommandLineRefusesBothAStateAndTimesAndABadPath) {
  const std::string diagram = test::source_dir() + "/diagrams/examples/mass_spring_damper.json";
  const std::string dir = test::temp_dir("saved_state_cli");
  const auto both = test::run_flotilla("linearize " + diagram + " --state " + dir +
                                       "/none.json --at 1 --out " + dir + "/o");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("by a saved state or by times, not both"), std::string::npos) << both.err;
  const auto missing =
      test::run_flotilla("linearize " + diagram + " --state " + dir + "/none.json --out " + dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json: cannot read the state file: the path does not exist"),
            std::string::npos)
      << missing.err;
  const auto folder =
      test::run_flotilla("linearize " + diagram + " --state " + dir + " --out " + dir + "/o");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("is a directory"), std::string::npos) << folder.err;
  const auto bad_save = test::run_flotilla("run " + diagram + " --out " + dir + "/r --save-state " +
                                           dir + "/no/such/state.json");
  EXPECT_EQ(bad_save.exit_code, 2);
  EXPECT_NE(bad_save.err.find("--save-state"), std::string::npos) << bad_save.err;
}

}  // namespace
}  // namespace flotilla::saved_state_test
