// Params' sizes: an integer from 1 to kMaxPortWidth, refused with a message naming the
// parameter's JSON path (and, above the limit, the limit).
#include <gtest/gtest.h>

#include "framework/engine/params.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::params_test {
namespace {

const char* kWhere = "d.json: /blocks/2/params";

TEST(ParamsWidth, AcceptsOneToTheLimit) {
  const Params p({{"width", 3}, {"largest", kMaxPortWidth}, {"one", 1.0}}, kWhere);
  EXPECT_EQ(p.width("width"), 3);
  EXPECT_EQ(p.width("largest"), kMaxPortWidth);
  EXPECT_EQ(p.width("one"), 1);
  EXPECT_EQ(p.width("absent", 7), 7);
  EXPECT_EQ(p.width("width", 7), 3);
}

TEST(ParamsWidth, RefusesAboveTheLimitNamingThePathAndTheLimit) {
  const Params p({{"size", kMaxPortWidth + 1}, {"big", 1e12}}, kWhere);
  EXPECT_DIAGRAM_ERROR(p.width("size"),
                       "d.json: /blocks/2/params/size: 10000001 is too large (at most 10000000)");
  EXPECT_DIAGRAM_ERROR(p.width("big", 1), "d.json: /blocks/2/params/big: ");
  EXPECT_DIAGRAM_ERROR(p.width("big", 1), "is too large (at most 10000000)");
}

TEST(ParamsWidth, RefusesBelowOneAndNonIntegers) {
  const Params p({{"zero", 0}, {"half", 1.5}, {"text", "3"}}, kWhere);
  EXPECT_DIAGRAM_ERROR(p.width("zero"),
                       "d.json: /blocks/2/params/zero: expected a width >= 1, got 0");
  EXPECT_DIAGRAM_ERROR(p.width("half"), "/params/half: expected an integer, got 1.5");
  EXPECT_DIAGRAM_ERROR(p.width("text"), "/params/text: expected an integer");
  EXPECT_DIAGRAM_ERROR(p.width("absent"), "missing parameter 'absent'");
}

TEST(ParamsWidths, ListsOfSizes) {
  const Params p({{"widths", {3, 1}}, {"one", 2}, {"big", {1, 20000000}}, {"zero", {1, 0}}},
                 kWhere);
  EXPECT_EQ(p.widths("widths"), (std::vector<int>{3, 1}));
  EXPECT_EQ(p.widths("one"), (std::vector<int>{2}));
  EXPECT_DIAGRAM_ERROR(p.widths("big"),
                       "d.json: /blocks/2/params/big/1: 20000000 is too large (at most 10000000)");
  EXPECT_DIAGRAM_ERROR(p.widths("zero"), "/params/zero/1: expected an integer >= 1, got 0");
}

}  // namespace
}  // namespace flotilla::params_test
