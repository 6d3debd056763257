// The generic blocks' registry entries: every type is registered with the
// documentation that `flotilla blocks` prints.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "framework/engine/registry.hpp"

namespace flotilla {
namespace {

TEST(GenericBlockCatalog, EveryTypeIsRegisteredAndDocumented) {
  const std::set<std::string> categories = {"sources", "math", "continuous", "discrete"};
  for (const char* name : {"Constant",
                           "Step",
                           "Sine",
                           "Clock",
                           "BandLimitedWhiteNoise",
                           "Gain",
                           "Sum",
                           "Product",
                           "Mux",
                           "Demux",
                           "Selector",
                           "Saturation",
                           "Integrator",
                           "StateSpace",
                           "FirstOrderFilter",
                           "Quadrature",
                           "ZeroOrderHold",
                           "UnitDelay",
                           "DiscreteStateSpace",
                           "Norm"}) {
    SCOPED_TRACE(name);
    const BlockType* type = Registry::global().find(name);
    ASSERT_NE(type, nullptr);
    EXPECT_EQ(type->name, name);
    EXPECT_TRUE(categories.count(type->category)) << type->category;
    EXPECT_FALSE(type->summary.empty());
    EXPECT_TRUE(static_cast<bool>(type->make));
    EXPECT_FALSE(type->outputs.empty());
    for (const auto& p : type->params) {
      EXPECT_FALSE(p.name.empty());
      EXPECT_FALSE(p.type.empty()) << p.name;
      EXPECT_FALSE(p.doc.empty()) << p.name;
    }
    for (const auto& port : type->inputs) EXPECT_FALSE(port.width.empty()) << port.name;
    for (const auto& port : type->outputs) EXPECT_FALSE(port.width.empty()) << port.name;
  }
}

}  // namespace
}  // namespace flotilla
