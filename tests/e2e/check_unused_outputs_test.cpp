// `flotilla check` warns (on standard error, exit code 0) about the block outputs that are
// connected to nothing: no connection, not logged (whole or in part), not into a Terminator.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/test_support.hpp"

namespace flotilla::test::check_unused_outputs_test {
namespace {

// A diagram with a Sine feeding an Integrator and `extra` blocks, connections and log.
std::string write_diagram(const std::string& name, const std::string& blocks,
                          const std::string& connections, const std::string& log) {
  const std::string path = temp_dir("unused_" + name) + "/" + name + ".json";
  std::ofstream(path) << R"({"blocks": [{"name": "src", "type": "Sine"},
      {"name": "x", "type": "Integrator"})"
                      << blocks << R"(], "connections": [{"from": "src.y", "to": "x.u"})"
                      << connections << R"(], "log": )" << log << "}";
  return path;
}

const char* kWarning = "flotilla: warning: ";

TEST(CheckUnusedOutputs, WarnsAboutAnOutputConnectedToNothing) {
  const std::string path =
      write_diagram("one", R"(, {"name": "d", "type": "Demux", "params": {"widths": [1, 1]}},
                              {"name": "two", "type": "Constant", "params": {"value": [1, 2]}})",
                    R"(, {"from": "two.y", "to": "d.u"})", R"({"x": "x.y", "first": "d.y1"})");
  const CommandResult r = run_flotilla("check " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("execution order:"), std::string::npos);  // the description as before
  EXPECT_EQ(r.err,
            "flotilla: warning: 1 output is connected to nothing (no connection, not logged; "
            "wire an output unused on purpose into a Terminator): d.y2\n");
}

TEST(CheckUnusedOutputs, ListsEveryUnusedOutputInBlockOrder) {
  const std::string path = write_diagram("several", R"(, {"name": "c", "type": "Clock"},
                                   {"name": "q", "type": "Quadrature"})",
                                         R"(, {"from": "c.y", "to": "q.u"})", "{}");
  const CommandResult r = run_flotilla("check " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 outputs are connected to nothing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("): x.y q.integral q.norm\n"), std::string::npos) << r.err;
}

// Used by a connection, by a Terminator, by a log of one element: no warning.
TEST(CheckUnusedOutputs, TerminatorsLogsAndConnectionsCountAsUses) {
  const std::string path =
      write_diagram("none", R"(, {"name": "end", "type": "Terminator"},
                  {"name": "v", "type": "Constant", "params": {"value": [1, 2, 3]}})",
                    R"(, {"from": "x.y", "to": "end.u"})", R"({"v1": "v.y[1]"})");
  const CommandResult r = run_flotilla("check " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find(kWarning), std::string::npos) << r.err;
  EXPECT_EQ(r.err, "");
}

// An output used only through a subsystem's Outport counts when what the Outport drives is
// used, and is reported when it is not.
TEST(CheckUnusedOutputs, ThroughSubsystemPorts) {
  const std::string dir = temp_dir("unused_subsystem");
  std::ofstream(dir + "/inner.json") << R"({"blocks": [
      {"name": "s", "type": "Sine"}, {"name": "out", "type": "Outport"}],
      "connections": [{"from": "s.y", "to": "out.u"}]})";
  std::ofstream(dir + "/used.json") << R"({"blocks": [{"name": "p", "subsystem": "inner.json"}],
      "connections": [], "log": {"y": "p.out"}})";
  std::ofstream(dir + "/unused.json")
      << R"({"blocks": [{"name": "p", "subsystem": "inner.json"}], "connections": []})";
  const CommandResult used = run_flotilla("check " + dir + "/used.json");
  EXPECT_EQ(used.exit_code, 0) << used.err;
  EXPECT_EQ(used.err, "");
  const CommandResult unused = run_flotilla("check " + dir + "/unused.json");
  EXPECT_EQ(unused.exit_code, 0) << unused.err;
  EXPECT_NE(unused.err.find("1 output is connected to nothing"), std::string::npos) << unused.err;
  EXPECT_NE(unused.err.find("): p/s.y\n"), std::string::npos) << unused.err;
}

}  // namespace
}  // namespace flotilla::test::check_unused_outputs_test
