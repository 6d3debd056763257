#include "framework/system.hpp"

#include <charconv>

#include "framework/error.hpp"

namespace flotilla {

int System::find_block(const std::string& name) const {
  auto it = block_index_.find(name);
  return it == block_index_.end() ? -1 : it->second;
}

namespace {

bool parse_index(std::string_view text, int& out) {
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && out >= 0;
}

}  // namespace

SignalSlice System::signal(const std::string& reference) const {
  std::string base = reference;
  std::string range;
  if (const auto open = reference.find('['); open != std::string::npos) {
    if (reference.back() != ']')
      throw DiagramError("signal '" + reference + "': expected 'block.port[i]' or '[i:j]'");
    base = reference.substr(0, open);
    range = reference.substr(open + 1, reference.size() - open - 2);
  }
  auto it = signal_names_.find(base);
  if (it == signal_names_.end() && base.find('.') == std::string::npos) {
    // "block" alone: the block's only output.
    const std::string prefix = base + ".";
    int matches = 0;
    for (auto jt = signal_names_.lower_bound(prefix);
         jt != signal_names_.end() && jt->first.compare(0, prefix.size(), prefix) == 0; ++jt)
      if (jt->first.find('.', prefix.size()) == std::string::npos) {
        it = jt;
        ++matches;
      }
    if (matches > 1)
      throw DiagramError("signal '" + reference + "': block '" + base +
                         "' has several outputs; name one as 'block.port'");
    if (matches == 0) it = signal_names_.end();
  }
  if (it == signal_names_.end()) {
    const auto dot = base.rfind('.');
    const std::string block = dot == std::string::npos ? base : base.substr(0, dot);
    std::string ports;
    const std::string prefix = block + ".";
    for (auto jt = signal_names_.lower_bound(prefix);
         jt != signal_names_.end() && jt->first.compare(0, prefix.size(), prefix) == 0; ++jt)
      if (jt->first.find('.', prefix.size()) == std::string::npos)
        ports += (ports.empty() ? "" : ", ") + jt->first.substr(prefix.size());
    if (ports.empty()) throw DiagramError("signal '" + reference + "': no block '" + block + "'");
    throw DiagramError("signal '" + reference + "': block '" + block + "' has no output '" +
                       base.substr(dot + 1) + "' (its outputs: " + ports + ")");
  }
  SignalSlice slice = it->second;
  if (range.empty()) return slice;
  int first = 0;
  int last = 0;
  const auto colon = range.find(':');
  const bool ok = colon == std::string::npos
                      ? parse_index(range, first) && ((last = first + 1), true)
                      : parse_index(range.substr(0, colon), first) &&
                            parse_index(range.substr(colon + 1), last);
  if (!ok || first >= last || last > slice.width)
    throw DiagramError("signal '" + reference + "': index out of range for a port of width " +
                       std::to_string(slice.width) + " (indices are 0-based; [i] or [i:j])");
  return {slice.offset + first, last - first};
}

}  // namespace flotilla
