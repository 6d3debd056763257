// Bad wiring: unknown blocks and ports, wrong directions, widths, inputs left open
// or driven twice, duplicate names, algebraic loops (and loops that are not).
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::wiring_test {
namespace {

TEST(ErrorsWiring, UnknownBlockListsTheBlocks) {
  const auto path = bad("wiring/unknown_block.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/to: ", "unknown block 'gain'",
                                          "'gain.u'", "blocks here: c, g"}));
}

TEST(ErrorsWiring, UnknownSourceBlockIsLocatedAtFrom) {
  const auto path = bad("wiring/unknown_source_block.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/from: ", "unknown block 'const'",
                                          "'const.y'", "blocks here: c, g"}));
}

// A connection to several inputs: each target is located by its index.
TEST(ErrorsWiring, UnknownBlockInAFanOutIsLocatedByItsIndex) {
  const auto path = bad("wiring/unknown_block_in_fanout.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/to/1: ", "unknown block 'gain'",
                                          "'gain.u'", "blocks here: c, g"}));
}

// Every target is checked to be a string before any is resolved: the number at index 1 is
// reported, not the unknown block at index 0.
TEST(ErrorsWiring, FanOutTargetThatIsNotAStringComesFirst) {
  const auto path = bad("wiring/fanout_target_not_a_string.json");
  const std::string message = load_error(path);
  EXPECT_TRUE(Mentions(message, {path, "/connections/0/to/1: ", "expected \"block.port\", got"}));
  EXPECT_EQ(message.find("nosuch"), std::string::npos) << message;
}

TEST(ErrorsWiring, EmptyFanOut) {
  const auto path = bad("wiring/fanout_empty.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/to: ", "non-empty array"}));
}

TEST(ErrorsWiring, UnknownPortListsThePorts) {
  const auto path = bad("wiring/unknown_port.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/1", "block 's'", "no input port 'u3'",
                                          "its inputs: u1, u2"}));
}

TEST(ErrorsWiring, UnknownSourcePortListsThePorts) {
  const auto path = bad("wiring/unknown_source_port.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0", "block 'c'",
                                          "no output port 'out'", "its outputs: y"}));
}

TEST(ErrorsWiring, OutputConnectedToAnOutput) {
  const auto path = bad("wiring/output_to_output.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0", "'g.y' is an output",
                                          "ends at an input", "inputs of 'g': u"}));
}

TEST(ErrorsWiring, InputUsedAsASource) {
  const auto path = bad("wiring/input_as_source.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/1", "'g.u' is an input",
                                          "starts at an output", "outputs of 'g': y"}));
}

TEST(ErrorsWiring, WidthMismatchNamesBothPortsAndWidths) {
  const auto path = bad("wiring/width_mismatch.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0", "width mismatch",
                                          "c.y has width 3", "g.u expects 2"}));
}

TEST(ErrorsWiring, InputNotConnected) {
  const auto path = bad("wiring/input_unconnected.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1: ", "input s.u2 is not connected"}));
}

TEST(ErrorsWiring, InputConnectedTwiceNamesBothDrivers) {
  const auto path = bad("wiring/input_connected_twice.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/1", "input g.u is connected twice",
                                          "from a.y", "/connections/0", "from b.y"}));
}

TEST(ErrorsWiring, DuplicateBlockNameNamesBothDeclarations) {
  const auto path = bad("wiring/duplicate_block_name.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/2/name: ", "duplicate block name 'g'", "/blocks/1"}));
}

TEST(ErrorsWiring, AlgebraicLoopNamesEveryBlockAndPortOfTheCycle) {
  const auto path = bad("wiring/algebraic_loop.json");
  const std::string message = load_error(path);
  EXPECT_TRUE(Mentions(
      message, {path, "algebraic loop", "g.y -> s.u2", "s.y -> g.u", "UnitDelay", "Integrator"}));
  // r feeds the loop but is not on it.
  EXPECT_EQ(message.find("r.y"), std::string::npos) << message;
}

TEST(ErrorsWiring, AlgebraicSelfLoop) {
  const auto path = bad("wiring/algebraic_self_loop.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "algebraic loop", "g.y -> g.u"}));
}

TEST(ErrorsWiring, AlgebraicLoopThroughASubsystemNamesItsInnerPorts) {
  const auto path = bad("wiring/algebraic_loop_through_subsystem.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "algebraic loop", "s.y -> amp/u.u", "amp/gain.u",
                                          "amp/gain.y", "-> s.u2"}));
}

TEST(ErrorsWiring, LoopBrokenByAnIntegratorIsAccepted) {
  const auto diagram = load_diagram(good("loop_broken_by_integrator.json"));
  EXPECT_EQ(diagram.system.state_size(), 1);
}

TEST(ErrorsWiring, LoopBrokenByAUnitDelayIsAccepted) {
  const auto diagram = load_diagram(good("loop_broken_by_unit_delay.json"));
  EXPECT_EQ(diagram.system.discrete_state_size(), 1);
}

TEST(ErrorsWiring, LoopBrokenInsideASubsystemIsAccepted) {
  const auto diagram = load_diagram(good("loop_broken_inside_subsystem.json"));
  EXPECT_GE(diagram.system.find_block("lag/x"), 0);
}

}  // namespace
}  // namespace flotilla::error_tests::wiring_test
