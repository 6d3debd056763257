#pragma once
// Checks of the shape of a diagram file's JSON values (an object with known keys, a string,
// an array, an identifier), each throwing a DiagramError at the SourceLocation of the
// offending value, e.g. "diagrams/a.json: /blocks/3/name: expected a string, got a number".
#include <initializer_list>
#include <string>
#include <string_view>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

// "null", "a boolean", "a number", "a string", "an array", "an object".
std::string type_name(const Json& value);

// A letter or '_' followed by letters, digits or '_' (at most 256 characters).
bool is_identifier(const std::string& s);

// `value` is an object (else "expected <expected>, got <type>") whose keys are all in `allowed`
// (a few keys: searched in place, nothing is allocated unless it fails).
void check_object(const Json& value, const SourceLocation& at, std::string_view expected,
                  std::initializer_list<std::string_view> allowed);

// obj[key] (which must exist), checked to be a string or an array; `at` locates obj.
std::string string_at(const Json& obj, const std::string& key, const SourceLocation& at);
const Json& array_at(const Json& obj, const std::string& key, const SourceLocation& at);

}  // namespace flotilla
