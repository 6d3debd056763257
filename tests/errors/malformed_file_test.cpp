// Malformed diagram files: not JSON, the wrong shape, unknown keys. Each message
// names the file, the JSON path (or line and column) and what was expected.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::malformed_file_test {
namespace {

TEST(ErrorsFile, NotJsonGivesLineAndColumn) {
  const auto path = bad("file/not_json.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "not valid JSON", "line 1, column"}));
}

TEST(ErrorsFile, TruncatedJsonGivesLineAndColumnOfTheEnd) {
  // The file ends after `"type": "Constant",` on line 3, 37 characters long.
  const auto path = bad("file/truncated.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "not valid JSON", "line 3, column 38", "unexpected end of input"}));
}

TEST(ErrorsFile, SyntaxErrorInTheMiddleGivesItsLine) {
  const auto path = bad("file/syntax_error_line_3.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "not valid JSON", "line 3, column", "expected '}'"}));
}

TEST(ErrorsFile, TopLevelNotAnObject) {
  const auto path = bad("file/top_level_array.json");
  EXPECT_TRUE(
      Mentions(load_error(path),
               {path, ": /: ", "expected a diagram object with \"blocks\"", "got an array"}));
}

TEST(ErrorsFile, BlocksMissing) {
  const auto path = bad("file/blocks_missing.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "missing \"blocks\"", "an array of blocks"}));
}

TEST(ErrorsFile, BlocksNotAnArray) {
  const auto path = bad("file/blocks_not_array.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks: ", "expected an array", "got an object"}));
}

TEST(ErrorsFile, BlockNotAnObject) {
  const auto path = bad("file/block_not_object.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/1: ", "expected a block", "got a string"}));
}

TEST(ErrorsFile, BlockMissingName) {
  const auto path = bad("file/block_missing_name.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/1: ", "missing \"name\""}));
}

TEST(ErrorsFile, BlockNameInvalid) {
  const auto path = bad("file/block_name_invalid.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/name: ", "'2nd-gain'",
                                          "a letter or '_' followed by letters, digits or '_'"}));
}

TEST(ErrorsFile, BlockNameNotAString) {
  const auto path = bad("file/block_name_not_string.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/0/name: ", "expected a string", "number"}));
}

TEST(ErrorsFile, BlockWithBothTypeAndSubsystem) {
  const auto path = bad("file/block_type_and_subsystem.json");
  EXPECT_TRUE(
      Mentions(load_error(path), {path, "/blocks/0: ", "\"type\"", "\"subsystem\"", "both"}));
}

TEST(ErrorsFile, BlockWithNeitherTypeNorSubsystem) {
  const auto path = bad("file/block_neither_type_nor_subsystem.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0: ", "\"type\"", "\"subsystem\""}));
}

TEST(ErrorsFile, UnknownTopLevelKeyListsTheAllowedOnes) {
  const auto path = bad("file/unknown_key_top_level.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/conections: ", "unknown key 'conections'",
                                          "allowed here:", "connections"}));
}

TEST(ErrorsFile, UnknownKeyInABlockListsTheAllowedOnes) {
  const auto path = bad("file/unknown_key_block.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/blocks/0/parameters: ",
                                          "unknown key 'parameters'", "allowed here:", "params"}));
}

TEST(ErrorsFile, UnknownKeyInAConnectionListsTheAllowedOnes) {
  const auto path = bad("file/unknown_key_connection.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/connections/0/too: ", "unknown key 'too'",
                                          "allowed here: comment, from, to"}));
}

TEST(ErrorsFile, UnknownKeyInTheSolverListsTheAllowedOnes) {
  const auto path = bad("file/unknown_key_solver.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "/solver/reltol: ", "unknown key 'reltol'",
                                          "allowed here:", "rtol"}));
}

TEST(ErrorsFile, ParamsNotAnObject) {
  const auto path = bad("file/params_not_object.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "/blocks/0/params: ", "expected an object", "got an array"}));
}

TEST(ErrorsFile, MissingFileIsNamed) {
  const auto path = bad("file/no_such_diagram.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "does not exist"}));
}

}  // namespace
}  // namespace flotilla::error_tests::malformed_file_test
