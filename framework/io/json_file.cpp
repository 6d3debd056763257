#include "framework/io/json_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "framework/engine/error.hpp"

namespace flotilla {

namespace {

// nlohmann's parser and the loader recurse per nesting level; deeper documents are refused
// before parsing so that no input can exhaust the stack.
constexpr int kMaxNesting = 200;

int nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{')
      deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}')
      --depth;
  }
  return deepest;
}

// nlohmann names the number ("number overflow parsing '1e999'"); "line L, column C: " of its
// first occurrence in the text, or "" if it is not found.
std::string overflow_position(const std::string& text, const std::string& what) {
  const auto open = what.find('\'');
  const auto close = what.rfind('\'');
  if (open == std::string::npos || close <= open + 1) return "";
  const std::string number = what.substr(open + 1, close - open - 1);
  const auto at = text.find(number);
  if (at == std::string::npos) return "";
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const auto line_start = text.rfind('\n', at);
  const auto column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
}

// "line L, column C" of the byte before `byte` (nlohmann's position of a syntax error).
std::string syntax_error_position(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

Json read_json_file(const std::string& path) {
  const SourceLocation file{path, ""};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiagramError(file, "cannot open the file (does it exist?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError(
        file, "arrays and objects nested deeper than " + std::to_string(kMaxNesting) + " levels");
  try {
    return Json::parse(text);
  } catch (const Json::out_of_range& e) {
    const std::string what = e.what();
    throw DiagramError(
        file, overflow_position(text, what) + "a number does not fit a double (" + what + ")");
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
    throw DiagramError(file,
                       "not valid JSON: " + syntax_error_position(text, e.byte) + ": " + what);
  }
}

Json parse_command_line_value(const std::string& text) {
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError("'" + text.substr(0, 40) + "...': nested deeper than " +
                       std::to_string(kMaxNesting) + " levels");
  try {
    return Json::parse(text);
  } catch (const Json::out_of_range& e) {
    throw DiagramError("'" + text + "': a number does not fit a double");
  } catch (const Json::parse_error&) {
    return Json("=" + text);
  }
}

}  // namespace flotilla
