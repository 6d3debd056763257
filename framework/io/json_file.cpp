#include "framework/io/json_file.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/search_path.hpp"
#include "framework/engine/user_files.hpp"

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

// "line L, column C" of the byte at `offset` (both counted from 1).
std::string line_column(const std::string& text, std::size_t offset) {
  return syntax_error_position(text, offset + 1);
}

// One open object or array while duplicate keys are looked for: an object's keys so far
// (with their offsets) and its current key, an array's current index.
struct OpenValue {
  bool object = false;
  std::size_t index = 0;
  std::string key;
  std::map<std::string, std::size_t> keys;
};

// The JSON pointer of the innermost open value (RFC 6901: '~' as "~0", '/' as "~1").
std::string pointer_of(const std::vector<OpenValue>& open) {
  std::string pointer;
  for (std::size_t i = 0; i + 1 < open.size(); ++i) {
    if (!open[i].object) {
      pointer += "/" + std::to_string(open[i].index);
      continue;
    }
    pointer += "/";
    for (char c : open[i].key) pointer += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  }
  return pointer;
}

// Builds the document as nlohmann's own DOM parser does (Json::parse), except that an
// object's keys are appended: ordered_json's insertion searches the keys already there, so
// an object of n keys cost n^2/2 comparisons (100000 parameters: 14 s). Two equal keys are
// both kept here and refused after the parse (check_duplicate_keys).
class AppendingDomBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit AppendingDomBuilder(Json& root) : root_(root) {}

  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(number_integer_t value) { return add(value); }
  bool number_unsigned(number_unsigned_t value) { return add(value); }
  bool number_float(number_float_t value, const string_t& /*text*/) { return add(value); }
  bool string(string_t& value) { return add(std::move(value)); }
  bool binary(binary_t& value) { return add(std::move(value)); }
  bool start_object(std::size_t /*size*/) { return open(Json::value_t::object); }
  bool key(string_t& name) {
    Json::object_t& object = open_.back()->get_ref<Json::object_t&>();
    object.emplace_back(std::move(name), nullptr);
    element_ = &object.back().second;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*size*/) { return open(Json::value_t::array); }
  bool end_array() { return close(); }
  // The parser's error (a parse_error, or out_of_range for a number beyond a double),
  // thrown as Json::parse throws it.
  template <class Exception>
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/, const Exception& e) {
    throw e;
  }

 private:
  template <class Value>
  bool add(Value&& value) {
    place(std::forward<Value>(value));
    return true;
  }
  // The value at its place: the root, the end of the open array, or the open object's
  // last key.
  template <class Value>
  Json* place(Value&& value) {
    if (open_.empty()) {
      root_ = Json(std::forward<Value>(value));
      return &root_;
    }
    if (open_.back()->is_array()) {
      open_.back()->get_ref<Json::array_t&>().emplace_back(std::forward<Value>(value));
      return &open_.back()->get_ref<Json::array_t&>().back();
    }
    *element_ = Json(std::forward<Value>(value));
    return element_;
  }
  bool open(Json::value_t type) {
    open_.push_back(place(type));
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }

  Json& root_;
  std::vector<Json*> open_;
  Json* element_ = nullptr;
};

// Json::parse(text) in time linear in the keys (AppendingDomBuilder); throws as it does.
Json parse_appending_keys(const std::string& text) {
  Json parsed;
  AppendingDomBuilder builder(parsed);
  Json::sax_parse(text, &builder);
  return parsed;
}

// nlohmann keeps the last of two equal keys of an object; a file that says a thing twice
// is refused instead, at the object's pointer with the line and column of both. `text` is
// valid JSON (it has been parsed), so a light scan suffices: the strings, brackets, commas.
void check_duplicate_keys(const std::string& text, const std::string& file) {
  std::vector<OpenValue> open;
  bool expect_key = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '{' || c == '[') {
      open.push_back(OpenValue{c == '{', 0, "", {}});
      expect_key = c == '{';
    } else if (c == '}' || c == ']') {
      if (!open.empty()) open.pop_back();
      expect_key = false;
    } else if (c == ',') {
      if (open.empty()) continue;
      if (open.back().object)
        expect_key = true;
      else
        ++open.back().index;
    } else if (c == '"') {
      const std::size_t start = i;
      bool escaped = false;
      for (++i; i < text.size() && (escaped || text[i] != '"'); ++i)
        escaped = !escaped && text[i] == '\\';
      if (!expect_key || open.empty()) continue;
      expect_key = false;
      const std::string raw = text.substr(start, i - start + 1);
      const std::string key = raw.find('\\') == std::string::npos
                                  ? raw.substr(1, raw.size() - 2)
                                  : Json::parse(raw).get<std::string>();
      auto [it, fresh] = open.back().keys.emplace(key, start);
      if (!fresh)
        throw DiagramError(SourceLocation{file, pointer_of(open)},
                           line_column(text, start) + ": duplicate key " + quoted_for_message(key) +
                               " (first at " + line_column(text, it->second) +
                               "); a key may appear once in an object");
      open.back().key = key;
    }
  }
}

}  // namespace

Json read_json_file(const std::string& path, const std::string& what) {
  return parse_json_text(read_regular_file(path, what), path);
}

Json parse_json_text(const std::string& text, const std::string& path) {
  const SourceLocation file{path, ""};
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError(
        file, "arrays and objects nested deeper than " + std::to_string(kMaxNesting) + " levels");
  // nlohmann's parser takes a NUL byte for the end of the input: "true\0garbage" would
  // load as true. JSON allows no NUL anywhere (outside strings only whitespace, inside
  // only escaped control characters).
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw DiagramError(file, "not valid JSON: " + line_column(text, nul) +
                                 ": a NUL byte (JSON text holds none; is this a binary file?)");
  Json parsed;
  try {
    parsed = parse_appending_keys(text);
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
  check_duplicate_keys(text, path);
  return parsed;
}

Json parse_command_line_value(const std::string& text) {
  if (nesting_depth(text) > kMaxNesting)
    throw DiagramError("'" + text.substr(0, 40) + "...': nested deeper than " +
                       std::to_string(kMaxNesting) + " levels");
  Json parsed;
  try {
    parsed = parse_appending_keys(text);
  } catch (const Json::out_of_range& e) {
    throw DiagramError("'" + text + "': a number does not fit a double");
  } catch (const Json::parse_error&) {
    return Json("=" + text);
  }
  check_duplicate_keys(text, "'" + text + "'");
  return parsed;
}

std::string find_diagram_file(const std::string& including_file, const std::string& relative,
                              const SourceLocation& at) {
  // "." for a file in the working folder: the name is then normalized as a subsystem's.
  std::string folder;
  if (!including_file.empty()) {
    folder = std::filesystem::path(including_file).parent_path().string();
    if (folder.empty()) folder = ".";
  }
  const SearchResult found = find_on_search_path(relative, folder, kDiagramPathVariable);
  if (!found.found && !search_path_folders(kDiagramPathVariable).empty())
    throw DiagramError(at, "'" + shown(relative) + "' does not exist: looked " + found.looked_in);
  return found.path;
}

}  // namespace flotilla
