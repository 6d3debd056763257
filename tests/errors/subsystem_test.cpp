// Bad subsystem instances: missing or broken files, include cycles, unknown instance
// parameters, ports the subsystem does not export, bad values bound by an instance.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::subsystem_test {
namespace {

TEST(ErrorsSubsystems, MissingFileNamesTheInstanceAndTheFile) {
  const auto path = bad("subsystems/missing_file.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/0/subsystem: ", "no_such_plant.json", "does not exist"}));
}

TEST(ErrorsSubsystems, SubsystemThatIsNotJson) {
  const auto path = bad("subsystems/not_json.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/subsystem: ", "truncated.json",
                                          "not valid JSON", "line 2"}));
}

TEST(ErrorsSubsystems, SubsystemIncludingItself) {
  const auto path = bad("subsystems/includes_itself.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "includes itself"}));
}

TEST(ErrorsSubsystems, SubsystemIncludingItselfNamesTheInstance) {
  const auto path = bad("subsystems/includes_itself.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0", "me"}));
}

TEST(ErrorsSubsystems, SubsystemsIncludingEachOtherListTheChain) {
  const auto path = bad("subsystems/mutual_include.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {"mutual_include.json", "includes itself", "parts/includes_back.json"}));
}

TEST(ErrorsSubsystems, UnknownInstanceParameterListsTheSubsystemsParameters) {
  const auto path = bad("subsystems/unknown_instance_parameter.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1/params/gain: ", "gain_through.json",
                                          "has no parameter 'gain'", "its parameters: k"}));
}

TEST(ErrorsSubsystems, ConnectionToAnInputTheSubsystemDoesNotExport) {
  const auto path = bad("subsystems/unexported_input.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/to: ", "subsystem 'amp'",
                                          "no input port 'gain'", "its inputs: u"}));
}

TEST(ErrorsSubsystems, ConnectionFromAnOutputTheSubsystemDoesNotExport) {
  const auto path = bad("subsystems/unexported_output.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/1/from: ", "subsystem 'amp'",
                                          "no output port 'gain'", "its outputs: y"}));
}

TEST(ErrorsSubsystems, BadValueBoundByAnInstanceNamesTheSubsystemParameter) {
  const auto path = bad("subsystems/instance_parameter_bad_value.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {"gain_through.json", "/blocks/1/params/gain", "\"large\""}));
}

TEST(ErrorsSubsystems, BadValueBoundByAnInstanceNamesTheInstance) {
  const auto path = bad("subsystems/instance_parameter_bad_value.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "amp2"}));
}

TEST(ErrorsSubsystems, UnknownVariantChoiceBoundByAnInstance) {
  const auto path = bad("subsystems/instance_variant_unknown_choice.json");
  EXPECT_TRUE(Mentions(load_error(path), {"with_variant.json", "/variants/source",
                                          "no choice 'three'", "choices: one, two"}));
}

TEST(ErrorsSubsystems, UnknownVariantChoiceBoundByAnInstanceNamesTheBinding) {
  const auto path = bad("subsystems/instance_variant_unknown_choice.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/variants/source", "'three'"}));
}

}  // namespace
}  // namespace flotilla::error_tests::subsystem_test
