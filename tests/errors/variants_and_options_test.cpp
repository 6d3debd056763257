// Variants (the file's defaults, choices given through LoadOptions) and parameter
// values given through LoadOptions (what --variant and --param set).
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::variants_and_options_test {
namespace {

TEST(ErrorsVariants, UnknownChoiceAsTheFilesDefault) {
  const auto path = bad("variants/unknown_default.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, ": /variants/source/default", "no choice 'ramp'",
                                          "choices: step, sine"}));
}

TEST(ErrorsVariants, NoDefaultAndNoChoiceGiven) {
  const auto path = bad("variants/no_default.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/variants/source: ", "no \"default\"", "choices: step, sine"}));
}

TEST(ErrorsVariants, UnknownVariantNameListsTheVariants) {
  LoadOptions options;
  options.variants["inptu"] = "sine";
  const auto path = good("command_line.json");
  EXPECT_TRUE(Mentions(load_error(path, options),
                       {path, "--variant inptu=sine", "no variant 'inptu'", "input (step|sine)"}));
}

TEST(ErrorsVariants, UnknownChoiceListsTheChoices) {
  LoadOptions options;
  options.variants["input"] = "ramp";
  const auto path = good("command_line.json");
  EXPECT_TRUE(Mentions(load_error(path, options), {path, "/variants/input", "--variant input=ramp",
                                                   "no choice 'ramp'", "choices: step, sine"}));
}

TEST(ErrorsVariants, KnownChoiceIsUsed) {
  LoadOptions options;
  options.variants["input"] = "sine";
  const auto diagram = load_diagram(good("command_line.json"), options);
  ASSERT_EQ(diagram.variants.size(), 1u);
  EXPECT_EQ(diagram.variants[0].choice, "sine");
}

TEST(ErrorsOptions, ParameterThatTheDiagramDoesNotHave) {
  LoadOptions options;
  options.parameters["kk"] = Json(2.0);
  const auto path = good("command_line.json");
  EXPECT_TRUE(Mentions(load_error(path, options),
                       {path, "--param kk", "no parameter 'kk'", "its parameters: k"}));
}

TEST(ErrorsOptions, ParameterExpressionWithAnUnknownName) {
  LoadOptions options;
  options.parameters["k"] = parse_command_line_value("foo+1");
  const auto path = good("command_line.json");
  EXPECT_TRUE(Mentions(load_error(path, options), {path, "unknown parameter 'foo'"}));
}

TEST(ErrorsOptions, ParameterOfTheWrongType) {
  LoadOptions options;
  options.parameters["k"] = Json("fast");
  const auto path = good("command_line.json");
  EXPECT_TRUE(Mentions(load_error(path, options), {path, "/blocks/1/params/gain", "\"fast\""}));
}

TEST(ErrorsOptions, CommandLineNumberTooLargeForADouble) {
  try {
    const Json value = parse_command_line_value("1e999");
    LoadOptions options;
    options.parameters["k"] = value;
    EXPECT_TRUE(Mentions(load_error(good("command_line.json"), options), {"/parameters/k"}));
  } catch (const Error& e) {
    EXPECT_TRUE(Mentions(e.what(), {"1e999"}));
  }
}

}  // namespace
}  // namespace flotilla::error_tests::variants_and_options_test
