// read_json_file builds the document itself (an object's keys appended, not inserted after
// a search): it must give what Json::parse gives, for every kind of value, and keep an
// object's keys in file order.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "framework/io/json_file.hpp"

namespace flotilla::json_parse_test {
namespace {

namespace fs = std::filesystem;

Json read_text(const std::string& text) {
  const fs::path file =
      fs::temp_directory_path() / ("flotilla_json_parse_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << text;
  const Json parsed = read_json_file(file.string());
  fs::remove(file);
  return parsed;
}

TEST(JsonParse, GivesWhatJsonParseGives) {
  for (const std::string text : {
           R"(null)",
           R"(true)",
           R"(-0)",
           R"(0.1)",
           R"(1e-320)",
           R"(18446744073709551615)",
           R"(-9223372036854775808)",
           R"(123456789012345678901234567890)",
           R"("a\u00e9\ud83d\ude00\n")",
           R"([])",
           R"({})",
           R"([[], {}, [[1, [2, [3]]]], {"a": {"b": {"c": []}}}])",
           R"({"z": 1, "a": [1, 2.5, "x", null, false], "m": {"k": {"j": [{"i": 0}]}}, "": ""})",
       }) {
    const Json expected = Json::parse(text);
    const Json parsed = read_text(text);
    EXPECT_EQ(parsed, expected) << text;
    EXPECT_EQ(parsed.dump(), expected.dump()) << text;  // the same types and key order
    if (expected.is_number()) {
      EXPECT_EQ(parsed.type(), expected.type()) << text;
    }
  }
}

TEST(JsonParse, AnObjectOfManyKeysKeepsTheirOrder) {
  std::string text = "{";
  for (int i = 0; i < 20000; ++i)
    text += (i ? ", \"k" : "\"k") + std::to_string(19999 - i) + "\": " + std::to_string(i);
  text += "}";
  const Json parsed = read_text(text);
  ASSERT_EQ(parsed.size(), 20000u);
  int i = 0;
  for (const auto& [key, value] : parsed.items()) {
    EXPECT_EQ(key, "k" + std::to_string(19999 - i));
    EXPECT_EQ(value, i);
    ++i;
  }
  EXPECT_EQ(parsed.dump(), Json::parse(text).dump());
}

TEST(JsonParse, ErrorsAreTheParsersAndDuplicateKeysAreRefused) {
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {R"({"a": 1,})", "not valid JSON: line 1, column 9"},
           {R"([1e400])", "a number does not fit a double"},
           {R"({"a": 1, "b": {"c": 2, "c": 3}})", "/b: line 1, column 24: duplicate key \"c\""},
       }) {
    try {
      read_text(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const DiagramError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse_command_line_value("[1, {\"a\": 2}]"), Json::parse("[1, {\"a\": 2}]"));
}

}  // namespace
}  // namespace flotilla::json_parse_test
