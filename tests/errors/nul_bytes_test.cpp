// A NUL byte anywhere in a JSON file is refused (nlohmann's parser would take it for the end
// of the input and load what comes before it), naming the file, line and column; the
// fuzzer found "true\0..." loading as true and then crashing the duplicate-key scan.
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::nul_bytes_test {
namespace {

TEST(ErrorsNulBytes, AfterACompleteValue) {
  const std::string path = bad("files/nul_byte_after_a_value.json");
  EXPECT_TRUE(Mentions(load_error(path),
                       {path, "not valid JSON: line 1, column 15: a NUL byte", "binary file"}));
}

TEST(ErrorsNulBytes, InsideAString) {
  const std::string path = bad("files/nul_byte_in_a_string.json");
  EXPECT_TRUE(Mentions(load_error(path), {path, "line 1, column 12: a NUL byte"}));
}

TEST(ErrorsNulBytes, InAnIncludedFile) {
  const TempDir dir("nul_include");
  write_file(dir.path() / "k.json", std::string("1\0\0", 3));
  write_file(dir.path() / "d.json",
             R"({"parameters": {"k": {"$include": "k.json"}}, "blocks": []})");
  const std::string message = load_error(dir.file("d.json"));
  EXPECT_TRUE(Mentions(message, {dir.file("d.json"), "k.json", "a NUL byte"}));
}

}  // namespace
}  // namespace flotilla::error_tests::nul_bytes_test
