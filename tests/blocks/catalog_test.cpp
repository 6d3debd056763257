// The registry's documentation against the blocks it makes, for every registered type:
// each is documented (what `flotilla blocks` prints), its documented ports are the ports
// the block built from typical parameters declares (names in order, and widths where the
// documentation gives them), and its required parameters are required. The registry is
// the one list of types: a type registered without typical parameters here fails.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "framework/engine/registry.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::catalog_test {
namespace {

using testing::make_block;

Json vessel_model() {
  std::ifstream in(test::source_dir() + "/models/cybership2.json");
  return Json::parse(in);
}

// Parameters with which each type builds with every documented port present (neighbour
// inputs included: m = 1), and the sizes given where that lets the widths be compared.
std::map<std::string, Json> typical_parameters() {
  const Json M = {{25.8, 0.0, 0.0}, {0.0, 33.8, 1.0948}, {0.0, 1.0948, 2.76}};
  return {
      {"Abs", {{"width", 2}}},
      {"AdaptiveWeights", {{"gamma", 1e4}, {"leakage", 0.001}, {"basis_size", 28}, {"width", 3}}},
      {"Backlash", {{"deadband_width", 0.5}, {"width", 2}}},
      {"Bias", {{"bias", {1.0, 2.0}}}},
      {"BandLimitedWhiteNoise", {{"sigma", {0.1, 0.2}}, {"sample_time", 0.1}}},
      {"Clock", Json::object()},
      {"Constant", {{"value", 0.5}, {"width", 2}}},
      {"CoulombViscousFriction", {{"offset", {1.0, 3.0}}, {"gain", 2.0}}},
      {"DeadZone", {{"lower_value", -1.0}, {"upper_value", 1.0}, {"width", 2}}},
      {"Demux", {{"widths", {3, 1}}}},
      {"DiscreteStateSpace",
       {{"A", {{0.5}}},
        {"B", {{1.0, 0.0}}},
        {"C", {{1.0}, {2.0}}},
        {"D", {{0.0, 0.0}, {0.0, 0.0}}},
        {"sample_time", 0.1}}},
      {"DotProduct", {{"width", 3}}},
      {"Delay", {{"sample_time", 0.1}, {"delay_length", 3}, {"width", 2}}},
      {"DiscreteFilter",
       {{"numerator", {1.0, 0.5}}, {"denominator", {1.0, -0.5}}, {"sample_time", 0.1}}},
      {"DiscreteIntegrator",
       {{"sample_time", 0.1}, {"integrator_method", "trapezoidal"}, {"width", 2}}},
      {"DiscretePID", {{"sample_time", 0.1}, {"D", 0.1}, {"width", 2}}},
      {"DiscreteTransferFunction",
       {{"numerator", {1.0}}, {"denominator", {1.0, -0.5}}, {"sample_time", 0.1}}},
      {"DscFilter", {{"gamma", 0.02}}},
      {"Fcn",
       {{"expression", {"u1[0] * u2 + sin(u1[1])", "u2 ? 1 : -1"}},
        {"inputs", 2},
        {"widths", {2, 1}}}},
      {"FirstOrderFilter", {{"time_constant", 0.5}, {"width", 2}}},
      {"FormationMetrics", {{"offsets", {{0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}}}},
      {"Gain", {{"gain", 2.0}, {"width", 2}}},
      {"GaussMarkov", {{"time_constant", 10.0}, {"width", 3}}},
      {"Integrator", {{"width", 2}, {"reset", "rising"}, {"upper_limit", 1.0}}},
      {"HitCrossing", {{"offset", {0.5, 1.0}}, {"direction", "rising"}}},
      {"KineticLaw", {{"k2", {119.0, 169.0, 13.8}}, {"M", M}}},
      {"Kinematics3Dof", Json::object()},
      {"Kinetics3Dof", {{"model", vessel_model()}}},
      {"LeaderTrajectory", Json::object()},
      {"LookupTable1D",
       {{"breakpoints", {0.0, 1.0, 2.0}}, {"table", {0.0, 1.0, 4.0}}, {"width", 2}}},
      {"LookupTable2D",
       {{"breakpoints_1", {0.0, 1.0}},
        {"breakpoints_2", {0.0, 1.0, 2.0}},
        {"table", {{0.0, 1.0, 2.0}, {3.0, 4.0, 5.0}}},
        {"width", 2}}},
      {"LogicalOperator", {{"operator", "OR"}, {"inputs", 3}, {"width", 2}}},
      {"MathFunction", {{"function", "log"}, {"width", 2}}},
      {"MatrixMultiply", {{"rows", 2}, {"inner", 3}, {"columns", 2}}},
      {"MultiportSwitch", {{"inputs", 3}, {"width", 2}}},
      {"MinMax", {{"function", "max"}, {"inputs", 3}, {"width", 2}}},
      {"Mux", {{"widths", {3, 1}}}},
      {"NeighborFeedforward", {{"a", {1.0}}, {"a0", 1.0}}},
      {"Norm", {{"width", 3}}},
      {"PositionVirtualLaw", {{"k1", 2.0}, {"a_d", 1.0}}},
      {"Product", {{"inputs", 3}, {"width", 2}}},
      {"Quadrature", {{"width", 3}}},
      {"Quantizer", {{"quantization_interval", 0.25}, {"width", 2}}},
      {"RadialBasis", Json::object()},
      {"RateLimiter", {{"rising_slew_rate", 2.0}, {"width", 2}}},
      {"RelationalOperator", {{"operator", ">="}, {"width", 2}}},
      {"Relay", {{"on_switch_value", 0.5}, {"off_switch_value", -0.5}, {"width", 2}}},
      {"Saturation", {{"lower", -1.0}, {"upper", 1.0}, {"width", 2}}},
      {"Selector", {{"indices", {0, 2}}, {"width", 3}}},
      {"Sign", {{"width", 2}}},
      {"Sine", {{"amplitude", {1.0, 2.0}}}},
      {"StatePredictor", {{"M", M}, {"h", {516.0, 676.0, 55.2}}, {"k2", {119.0, 169.0, 13.8}}}},
      {"StateSpace",
       {{"A", {{0.0, 1.0}, {-1.0, -0.5}}},
        {"B", {{0.0}, {1.0}}},
        {"C", {{1.0, 0.0}}},
        {"D", {{0.0}}}}},
      {"TransferFunction", {{"numerator", {1.0, 2.0}}, {"denominator", {1.0, 3.0, 2.0}}}},
      {"ZeroPole", {{"zeros", {-2.0}}, {"poles", Json::array({-1.0, {-1.0, 2.0}, {-1.0, -2.0}})}}},
      {"PID",
       {{"P", 2.0},
        {"D", 0.5},
        {"upper_saturation_limit", 1.0},
        {"anti_windup_method", "back_calculation"}}},
      {"Derivative", {{"time_constant", 0.01}, {"width", 2}}},
      {"Step", {{"step_time", 1.0}}},
      {"Pulse", {{"period", 2.0}}},
      {"FromFile",
       {{"file", test::source_dir() + "/diagrams/examples/data/pump_schedule.csv"},
        {"columns", {"inflow", "inflow"}}}},
      {"TimeSeries", {{"time", {0.0, 1.0}}, {"values", {{1.0, 2.0}, {3.0, 4.0}}}}},
      {"Chirp", {{"width", 2}}},
      {"SignalGenerator", {{"waveform", "square"}, {"width", 2}}},
      {"RandomNumber", {{"variance", 2.0}, {"width", 2}}},
      {"UniformRandomNumber", {{"minimum", 0.0}, {"width", 2}}},
      {"Ramp", {{"slope", 2.0}}},
      {"Stop", {{"width", 2}}},
      {"Sum", {{"signs", "+-"}, {"width", 2}}},
      {"SurfaceError",
       {{"a", {1.0}},
        {"a0", 1.0},
        {"offset", {0.0, 0.0, 0.0}},
        {"neighbor_offsets", {{-1.0, 0.0, 0.0}}}}},
      {"Switch", {{"criteria", "u2 > threshold"}, {"threshold", 0.5}, {"width", 2}}},
      {"Terminator", {{"width", 2}}},
      {"Trigonometry", {{"function", "cos"}, {"width", 2}}},
      {"TransportDelay", {{"delay_time", 0.5}, {"width", 2}}},
      {"VariableTransportDelay", {{"maximum_delay", 2.0}, {"width", 2}}},
      {"UnitDelay", {{"sample_time", 0.1}, {"width", 2}}},
      {"VirtualLaw", {{"k1", 2.0}, {"a_d", 1.0}}},
      {"ZPredictor",
       {{"a_d", 2.0}, {"h2", 1.0}, {"k1", 1.0}, {"gamma_omega", 1.0}, {"leakage", 0.0}}},
      {"ZeroOrderHold", {{"sample_time", 0.1}, {"width", 2}}},
  };
}

std::optional<int> as_integer(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  return std::stoi(text);
}

// The width a port's documentation gives, when it gives one: a number, or the name of an
// integer parameter (its typical value, else its documented default).
std::optional<int> documented_width(const BlockType& type, const PortDoc& port,
                                    const Json& params) {
  if (auto n = as_integer(port.width)) return n;
  for (const ParamDoc& p : type.params) {
    if (p.name != port.width) continue;
    if (params.contains(p.name) && params[p.name].is_number_integer())
      return params[p.name].get<int>();
    return as_integer(p.default_value);
  }
  return std::nullopt;
}

// Compares documented ports with declared ones, in order. A documented name "u1, u2, ..."
// stands for the consecutive ports u1, u2, ... (at least one).
template <class Ports>
void expect_ports_match(const BlockType& type, const std::vector<PortDoc>& docs, const Ports& ports,
                        const Json& params, const char* kind) {
  std::size_t k = 0;
  for (const PortDoc& doc : docs) {
    SCOPED_TRACE(std::string(kind) + " " + doc.name);
    std::vector<std::size_t> matched;
    if (doc.name.ends_with(", ...")) {
      const std::string stem = doc.name.substr(0, doc.name.find_first_of("0123456789"));
      for (int i = 1; k < ports.size() && ports[k].name == stem + std::to_string(i); ++i)
        matched.push_back(k++);
    } else if (k < ports.size() && ports[k].name == doc.name) {
      matched.push_back(k++);
    }
    ASSERT_FALSE(matched.empty()) << "documented, but the block declares "
                                  << (k < ports.size() ? "'" + ports[k].name + "'" : "no more")
                                  << " here";
    if (auto width = documented_width(type, doc, params)) {
      for (std::size_t i : matched) EXPECT_EQ(ports[i].width, *width) << ports[i].name;
    }
  }
  for (; k < ports.size(); ++k) ADD_FAILURE() << kind << " '" << ports[k].name << "' undocumented";
}

// Inport and Outport (category "subsystem") are registered for their documentation; the
// loader makes them ports of the builder, not blocks (Registry::make refuses them).
bool is_subsystem_port(const BlockType& type) {
  return type.category == "subsystem";
}

TEST(BlockCatalog, EveryTypeHasTypicalParametersHere) {
  const auto typical = typical_parameters();
  std::set<std::string> registered;
  for (const BlockType* type : Registry::global().all()) {
    if (is_subsystem_port(*type)) continue;
    registered.insert(type->name);
    EXPECT_TRUE(typical.count(type->name)) << "add typical parameters for " << type->name;
  }
  for (const auto& [name, params] : typical)
    EXPECT_TRUE(registered.count(name)) << name << " is not a registered type";
}

TEST(BlockCatalog, EveryTypeIsDocumented) {
  const std::set<std::string> categories = {"sources",         "math",  "continuous", "discrete",
                                            "discontinuities", "logic", "sinks",      "control",
                                            "marine",          "neural"};
  for (const BlockType* type : Registry::global().all()) {
    SCOPED_TRACE(type->name);
    if (is_subsystem_port(*type)) continue;  // SubsystemPortsAreDocumentedAndNotMade
    EXPECT_TRUE(categories.count(type->category)) << type->category;
    EXPECT_FALSE(type->summary.empty());
    EXPECT_TRUE(static_cast<bool>(type->make));
    EXPECT_EQ(type->outputs.empty(), type->category == "sinks");  // a sink has no outputs
    std::set<std::string> seen;
    for (const auto& p : type->params) {
      EXPECT_FALSE(p.name.empty());
      EXPECT_TRUE(seen.insert(p.name).second) << p.name << " documented twice";
      EXPECT_FALSE(p.type.empty()) << p.name;
      EXPECT_FALSE(p.doc.empty()) << p.name;
    }
    for (const auto& port : type->inputs) EXPECT_FALSE(port.width.empty()) << port.name;
    for (const auto& port : type->outputs) EXPECT_FALSE(port.width.empty()) << port.name;
  }
}

TEST(BlockCatalog, SubsystemPortsAreDocumentedAndNotMade) {
  const BlockType* inport = Registry::global().find("Inport");
  const BlockType* outport = Registry::global().find("Outport");
  ASSERT_NE(inport, nullptr);
  ASSERT_NE(outport, nullptr);
  for (const BlockType* type : {inport, outport}) {
    SCOPED_TRACE(type->name);
    EXPECT_EQ(type->category, "subsystem");
    ASSERT_EQ(type->params.size(), 1u);
    EXPECT_EQ(type->params[0].name, "width");
    EXPECT_EQ(type->params[0].default_value, "1");
    EXPECT_DIAGRAM_ERROR(make_block(type->name, Json::object()), "only the diagram loader");
  }
  // An Inport is a source inside its file (one output y), an Outport a destination (u).
  ASSERT_TRUE(inport->inputs.empty());
  ASSERT_EQ(inport->outputs.size(), 1u);
  EXPECT_EQ(inport->outputs[0].name, "y");
  ASSERT_TRUE(outport->outputs.empty());
  ASSERT_EQ(outport->inputs.size(), 1u);
  EXPECT_EQ(outport->inputs[0].name, "u");
}

TEST(BlockCatalog, DocumentedPortsAreTheDeclaredOnes) {
  const auto typical = typical_parameters();
  for (const BlockType* type : Registry::global().all()) {
    SCOPED_TRACE(type->name);
    auto it = typical.find(type->name);
    if (it == typical.end()) continue;  // reported by EveryTypeHasTypicalParametersHere
    std::unique_ptr<Block> block;
    ASSERT_NO_THROW(block = make_block(type->name, it->second));
    expect_ports_match(*type, type->inputs, block->input_ports(), it->second, "input");
    expect_ports_match(*type, type->outputs, block->output_ports(), it->second, "output");
  }
}

TEST(BlockCatalog, DocumentedRequiredParametersAreRequired) {
  const auto typical = typical_parameters();
  for (const BlockType* type : Registry::global().all()) {
    auto it = typical.find(type->name);
    if (it == typical.end()) continue;
    for (const ParamDoc& p : type->params) {
      if (!p.default_value.empty()) continue;
      SCOPED_TRACE(type->name + "." + p.name);
      ASSERT_TRUE(it->second.contains(p.name)) << "required, so typical parameters give it";
      Json without = it->second;
      without.erase(p.name);
      EXPECT_DIAGRAM_ERROR(make_block(type->name, without), "missing parameter '" + p.name + "'");
    }
  }
}

}  // namespace
}  // namespace flotilla::catalog_test
