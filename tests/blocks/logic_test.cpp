// RelationalOperator and LogicalOperator: outputs, surfaces, handlers, major steps, initial
// modes, parameters, registry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "blocks/generic/logical_operator.hpp"
#include "blocks/generic/relational_operator.hpp"
#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::logic_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kNoEvent = -std::numeric_limits<double>::infinity();
constexpr CrossingDirection kRising = CrossingDirection::kRising;
constexpr CrossingDirection kFalling = CrossingDirection::kFalling;

// Each operator: its value at u1 < u2, u1 == u2, u1 > u2, and after a rising and a falling
// crossing of u1 - u2.
struct RelationCase {
  const char* name;
  blocks::Relation relation;
  double less, equal, greater, after_rising, after_falling;
};
const RelationCase kRelations[] = {
    {"==", blocks::Relation::kEqual, 0, 1, 0, 0, 0},
    {"~=", blocks::Relation::kNotEqual, 1, 0, 1, 1, 1},
    {"<", blocks::Relation::kLess, 1, 0, 0, 0, 1},
    {"<=", blocks::Relation::kLessOrEqual, 1, 1, 0, 0, 1},
    {">", blocks::Relation::kGreater, 0, 0, 1, 1, 0},
    {">=", blocks::Relation::kGreaterOrEqual, 0, 1, 1, 1, 0},
};

TEST(RelationalOperator, EveryOperatorInitiallyAndAtCrossings) {
  for (const RelationCase& c : kRelations) {
    SCOPED_TRACE(c.name);
    blocks::RelationalOperator block(c.relation, 3);
    EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
    EXPECT_EQ(block.zero_crossing_count(), 3);
    EXPECT_EQ(block.zero_crossing_surfaces()[2].name, "[2]");
    EXPECT_EQ(block.zero_crossing_surfaces()[0].direction, CrossingDirection::kEither);
    BlockHarness h(block);
    h.set_input("u1", vec({1.0, 2.0, 3.0}));
    h.set_input("u2", vec({2.0, 2.0, 2.0}));
    EXPECT_EQ(h.initial_modes(), vec({c.less, c.equal, c.greater, kNoEvent}));
    EXPECT_EQ(h.output("y"), vec({c.less, c.equal, c.greater}));
    EXPECT_EQ(h.zero_crossings(), vec({-1.0, 0.0, 1.0}));
    // Located (u1 - u2 within rounding of 0, either side): from the direction.
    h.set_input("u1", vec({2.0 - 4e-16, 2.0 + 4e-16, 2.0}));
    h.set_time(0.25);
    h.fire({{0, kRising}, {1, kFalling}});
    EXPECT_EQ(h.modes(), vec({c.after_rising, c.after_falling, c.greater, 0.25}));
    h.major_step();  // at the event: kept
    EXPECT_EQ(h.modes(), vec({c.after_rising, c.after_falling, c.greater, 0.25}));
  }
}

// A held input that jumps (here to equality) switches at the next major step.
TEST(RelationalOperator, MajorStepFollowsTheValues) {
  blocks::RelationalOperator block(blocks::Relation::kGreaterOrEqual, 1);
  BlockHarness h(block);
  h.set_input("u1", vec({1.0}));
  h.set_input("u2", vec({3.0}));
  h.initial_modes();
  h.set_input("u1", vec({3.0}));
  h.set_time(2.0);
  h.major_step();
  EXPECT_EQ(h.modes(), vec({1.0, kNoEvent}));
  EXPECT_EQ(h.output("y")[0], 1.0);
  // Detection off: a step crossed falling and ended well below.
  h.set_input("u1", vec({-7.0}));
  h.set_time(2.5);
  h.fire({{0, kFalling}});
  EXPECT_EQ(h.modes(), vec({0.0, 2.5}));
}

TEST(RelationalOperator, Registry) {
  for (const RelationCase& c : kRelations) {
    auto block = make_block("RelationalOperator", {{"operator", c.name}});
    BlockHarness h(*block);
    h.set_input("u1", vec({-1.0}));
    h.set_input("u2", vec({1.0}));
    EXPECT_EQ(h.initial_modes()[0], c.less) << c.name;
  }
  auto defaults = make_block("RelationalOperator", {{"width", 2}});  // <=
  EXPECT_EQ(defaults->input_ports()[1].width, 2);
  BlockHarness h(*defaults);
  h.set_input("u1", vec({1.0, 1.0}));
  h.set_input("u2", vec({1.0, 0.0}));
  EXPECT_EQ(h.initial_modes(), vec({1.0, 0.0, kNoEvent}));
  auto bang = make_block("RelationalOperator", {{"operator", "!="}});
  BlockHarness hb(*bang);
  hb.set_input("u1", vec({1.0}));
  hb.set_input("u2", vec({0.0}));
  EXPECT_EQ(hb.initial_modes()[0], 1.0);
  EXPECT_DIAGRAM_ERROR(make_block("RelationalOperator", {{"operator", "=<"}}),
                       "test.json: /blocks/0/params/operator: expected \"==\", \"~=\", \"<\", "
                       "\"<=\", \">\", \">=\" or \"!=\", got \"=<\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("RelationalOperator", Json({{"operator", ">"}}));
}

// Each operator's truth table over two inputs (0 0, 0 1, 1 0, 1 1), elements of u1 and u2.
TEST(LogicalOperator, TruthTables) {
  const struct {
    blocks::Logic logic;
    Eigen::Vector4d y;
  } cases[] = {
      {blocks::Logic::kAnd, {0, 0, 0, 1}},  {blocks::Logic::kOr, {0, 1, 1, 1}},
      {blocks::Logic::kNand, {1, 1, 1, 0}}, {blocks::Logic::kNor, {1, 0, 0, 0}},
      {blocks::Logic::kXor, {0, 1, 1, 0}},  {blocks::Logic::kNxor, {1, 0, 0, 1}},
  };
  for (const auto& c : cases) {
    blocks::LogicalOperator block(c.logic, 2, 4);
    EXPECT_EQ(block.zero_crossing_count(), 0);
    EXPECT_EQ(block.mode_size(), 0);
    EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
    BlockHarness h(block);
    h.set_input("u1", Eigen::Vector4d(0.0, 0.0, -2.5, 1.0));  // non-zero is true
    h.set_input("u2", Eigen::Vector4d(0.0, 1e-300, 0.0, NAN));
    EXPECT_EQ(h.output("y"), Eigen::VectorXd(c.y)) << static_cast<int>(c.logic);
  }
}

TEST(LogicalOperator, ThreeInputsOneInputAndNot) {
  blocks::LogicalOperator xor3(blocks::Logic::kXor, 3, 1);
  BlockHarness h(xor3);
  h.set_input("u1", vec({1.0}));
  h.set_input("u2", vec({1.0}));
  h.set_input("u3", vec({1.0}));
  EXPECT_EQ(h.output("y")[0], 1.0);  // three true: odd
  // One input: the operator over its elements, one output.
  blocks::LogicalOperator all(blocks::Logic::kAnd, 1, 3);
  EXPECT_EQ(all.output_ports()[0].width, 1);
  BlockHarness ha(all);
  ha.set_input("u1", vec({1.0, 2.0, 3.0}));
  EXPECT_EQ(ha.output("y")[0], 1.0);
  ha.set_input("u1", vec({1.0, 0.0, 3.0}));
  EXPECT_EQ(ha.output("y")[0], 0.0);
  blocks::LogicalOperator negation(blocks::Logic::kNot, 1, 3);
  EXPECT_EQ(negation.output_ports()[0].width, 3);
  BlockHarness hn(negation);
  hn.set_input("u1", vec({1.0, 0.0, -3.0}));
  EXPECT_EQ(hn.output("y"), vec({0.0, 1.0, 0.0}));
  EXPECT_DIAGRAM_ERROR(blocks::LogicalOperator l(blocks::Logic::kNot, 2, 1),
                       "NOT takes one input, got inputs = 2");
}

TEST(LogicalOperator, Registry) {
  auto block = make_block("LogicalOperator", Json::object());  // AND of two
  ASSERT_EQ(block->input_ports().size(), 2u);
  BlockHarness h(*block);
  h.set_input("u1", vec({1.0}));
  h.set_input("u2", vec({0.0}));
  EXPECT_EQ(h.output("y")[0], 0.0);
  auto negation = make_block("LogicalOperator", {{"operator", "NOT"}, {"width", 2}});
  ASSERT_EQ(negation->input_ports().size(), 1u);
  EXPECT_EQ(negation->output_ports()[0].width, 2);
  auto nor = make_block("LogicalOperator", {{"operator", "NOR"}, {"inputs", 3}});
  EXPECT_EQ(nor->input_ports().size(), 3u);
  EXPECT_DIAGRAM_ERROR(make_block("LogicalOperator", {{"operator", "NOT"}, {"inputs", 2}}),
                       "test.json: /blocks/0/params/inputs: NOT takes one input, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("LogicalOperator", {{"operator", "and"}}),
                       "test.json: /blocks/0/params/operator: expected \"AND\", \"OR\", \"NAND\", "
                       "\"NOR\", \"XOR\", \"NXOR\" or \"NOT\", got \"and\"");
  EXPECT_DIAGRAM_ERROR(make_block("LogicalOperator", {{"inputs", 0}}),
                       "test.json: /blocks/0/params/inputs: expected an integer in [1, 1024], "
                       "got 0");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("LogicalOperator", Json({{"operator", "OR"}}));
}

}  // namespace
}  // namespace flotilla::logic_test
