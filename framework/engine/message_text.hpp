#pragma once
// User-supplied text in messages: names, paths and lists as a message shows them.
//
// A name comes from a file or the command line and may be anything: megabytes long, or
// holding control characters (an escape sequence that recolours the terminal, a line
// break that forges a line of the message) or bytes that are not UTF-8. A message shows
//  - control characters and invalid UTF-8 escaped: "\n", "\t", "\r", "\x1b", "\xff"
//    (and the C1 controls and the bidirectional overrides as "\u0085", "\u202e");
//  - a name longer than kMaxShownName bytes as its start, "...", and its length:
//    "aaaaaaaa... (100000 bytes)";
//  - a list of at most kMaxListBytes bytes, then "... and N more".
// Every flotilla::Error passes its message through message_text (error.hpp): the escapes
// hold for every message, whatever its source; the command line bounds the whole message
// it prints (bounded_message) as a last guard.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace flotilla {

inline constexpr std::size_t kMaxShownName = 200;      // a longer name is shortened
inline constexpr std::size_t kShownNameStart = 64;     // the bytes of a shortened name's start
inline constexpr std::size_t kMaxShownToken = 1000;    // message_text: a longer run without spaces
inline constexpr std::size_t kMaxListBytes = 800;      // a list's entries shown in full
inline constexpr std::size_t kMaxMessageBytes = 4000;  // bounded_message's default

// `text` with every control character, invalid UTF-8 byte, C1 control and bidirectional
// override escaped (a backslash itself is left as it is, so escaping twice changes nothing).
std::string escaped(std::string_view text);

// A name as a message shows it: escaped, and over kMaxShownName bytes shortened to its start,
// "..." and its length in bytes.
std::string shown(std::string_view name);

// The entries shown (shown()), separated by `sep`, until they fill kMaxListBytes; then
// "... and N more". "none" for an empty list.
std::string shown_list(const std::vector<std::string>& items, const char* sep = ", ");

// A whole message as Error keeps it: escaped like a name, except a line break followed by
// two spaces (the continuation lines "\n  in subsystem instance ..."), and every run of more
// than kMaxShownToken bytes without a space shortened like a long name.
std::string message_text(std::string_view message);

// message_text(message), at most about `max_bytes` long: a longer one keeps its start and
// says how long it was ("... (the message, 5000000 bytes, is shortened)").
std::string bounded_message(std::string_view message, std::size_t max_bytes = kMaxMessageBytes);

}  // namespace flotilla
