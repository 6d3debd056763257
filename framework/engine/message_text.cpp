#include "framework/engine/message_text.hpp"

#include <cstdint>

namespace flotilla {

namespace {

const char* const kHex = "0123456789abcdef";

void append_byte_escape(std::string& out, unsigned char c) {
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 0xf];
}

void append_code_point_escape(std::string& out, std::uint32_t cp) {
  out += "\\u";
  for (int shift = 12; shift >= 0; shift -= 4) out += kHex[(cp >> shift) & 0xf];
}

// The length of the valid UTF-8 sequence at text[i] (a lead byte >= 0x80) and its code
// point; 0 when it is not valid (a stray continuation, overlong, a surrogate, too large,
// truncated).
std::size_t utf8_sequence(std::string_view text, std::size_t i, std::uint32_t& cp) {
  const auto c = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  std::uint32_t min = 0;
  if (c >= 0xc2 && c <= 0xdf) {
    n = 2, cp = c & 0x1fu, min = 0x80;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 3, cp = c & 0x0fu, min = 0x800;
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 4, cp = c & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto d = static_cast<unsigned char>(text[i + k]);
    if ((d & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3fu);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return n;
}

// C1 controls, line and paragraph separators, and the marks and overrides that reorder
// text on a terminal ("Trojan Source").
bool invisible(std::uint32_t cp) {
  return (cp >= 0x80 && cp <= 0x9f) || cp == 0x200e || cp == 0x200f || cp == 0x2028 ||
         cp == 0x2029 || (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069);
}

void append_escaped(std::string& out, std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (c < 0x80) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\t')
        out += "\\t";
      else if (c == '\r')
        out += "\\r";
      else
        append_byte_escape(out, c);
      ++i;
    } else {
      std::uint32_t cp = 0;
      const std::size_t n = utf8_sequence(text, i, cp);
      if (n == 0) {
        append_byte_escape(out, c);
        ++i;
      } else {
        if (invisible(cp))
          append_code_point_escape(out, cp);
        else
          out.append(text.substr(i, n));
        i += n;
      }
    }
  }
}

// The start of a long text, cut before a UTF-8 continuation byte where one is near, then
// "..." and the length.
void append_shortened(std::string& out, std::string_view text) {
  std::size_t cut = kShownNameStart;
  for (int back = 0; back < 3 && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80;
       ++back)
    --cut;
  append_escaped(out, text.substr(0, cut));
  out += "... (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  append_escaped(out, text);
  return out;
}

std::string shown(std::string_view name) {
  std::string out;
  if (name.size() > kMaxShownName)
    append_shortened(out, name);
  else
    append_escaped(out, name);
  return out;
}

std::string shown_list(const std::vector<std::string>& items, const char* sep) {
  if (items.empty()) return "none";
  std::string out;
  std::size_t n = 0;
  for (; n < items.size(); ++n) {
    const std::string item = shown(items[n]);
    if (n > 0 && out.size() + item.size() > kMaxListBytes) break;
    out += (n > 0 ? sep : "") + item;
  }
  if (n < items.size()) out += "... and " + std::to_string(items.size() - n) + " more";
  return out;
}

std::string message_text(std::string_view message) {
  std::string out;
  out.reserve(message.size());
  for (std::size_t i = 0; i <= message.size();) {
    std::size_t end = message.find(' ', i);
    if (end == std::string_view::npos) end = message.size();
    std::string_view word = message.substr(i, end - i);
    // A line break before the two spaces of a continuation line stays one.
    const bool line_break =
        !word.empty() && word.back() == '\n' && message.substr(end, 2) == std::string_view("  ", 2);
    if (line_break) word.remove_suffix(1);
    if (word.size() > kMaxShownToken)
      append_shortened(out, word);
    else
      append_escaped(out, word);
    if (line_break) out += '\n';
    if (end < message.size()) out += ' ';
    i = end + 1;
  }
  return out;
}

std::string bounded_message(std::string_view message, std::size_t max_bytes) {
  std::string text = message_text(message);
  if (text.size() <= max_bytes) return text;
  const std::size_t original = text.size();
  std::size_t cut = max_bytes > 100 ? max_bytes - 100 : max_bytes;
  // Not inside a UTF-8 sequence, nor inside an escape ("\x1b", "\u202e").
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;
  const std::size_t backslash = text.rfind('\\', cut);
  if (backslash != std::string::npos && cut - backslash < 6) cut = backslash;
  text.resize(cut);
  return text + "... (the message, " + std::to_string(original) + " bytes, is shortened)";
}

}  // namespace flotilla
