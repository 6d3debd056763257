#include "framework/engine/wiring.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <unordered_map>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

template <class Ports>
std::vector<std::string> names_of(const Ports& ports) {
  std::vector<std::string> out;
  for (const auto& p : ports) out.push_back(p.name);
  return out;
}

// The entries by name.
class EntryIndex {
 public:
  EntryIndex(const std::vector<DiagramEntry>& entries, const EntryNames& names)
      : entries_(entries), names_(names) {}

  // Resolves "block.port" (or "block" for a block with one port of that direction) to
  // a port of the given direction.
  PortId resolve(const std::string& ref, bool output, const SourceLocation& origin) const;

 private:
  // Throws the error for a reference whose block exists but whose port does not (`dot`:
  // where the reference's port begins, npos if it names none).
  [[noreturn]] void fail(const std::string& ref, std::size_t dot, bool output,
                         const SourceLocation& origin, const Block& b) const;

  const std::vector<DiagramEntry>& entries_;
  const EntryNames& names_;
};

PortId EntryIndex::resolve(const std::string& ref, bool output,
                           const SourceLocation& origin) const {
  const auto dot = ref.rfind('.');
  const std::string_view block_name =
      dot == std::string::npos ? std::string_view(ref) : std::string_view(ref).substr(0, dot);
  auto it = names_.find(block_name);
  if (it == names_.end())
    throw DiagramError(located_error(
        origin, "unknown block '" + shown(std::string(block_name)) + "' in '" + shown(ref) + "'"));
  const Block& b = *entries_[it->second].block;
  // The common case first, without copying a name: the errors list the ports.
  auto find = [&](const auto& ports) -> int {
    if (dot == std::string::npos) return ports.size() == 1 ? 0 : -1;
    const std::string_view port = std::string_view(ref).substr(dot + 1);
    for (std::size_t k = 0; k < ports.size(); ++k)
      if (ports[k].name == port) return static_cast<int>(k);
    return -1;
  };
  const int k = output ? find(b.output_ports()) : find(b.input_ports());
  if (k < 0) fail(ref, dot, output, origin, b);
  return {it->second, k};
}

void EntryIndex::fail(const std::string& ref, std::size_t dot, bool output,
                      const SourceLocation& origin, const Block& b) const {
  const std::string block_name = dot == std::string::npos ? ref : ref.substr(0, dot);
  const auto outs = names_of(b.output_ports());
  const auto ins = names_of(b.input_ports());
  const auto& wanted = output ? outs : ins;
  const auto& other = output ? ins : outs;
  const char* role = output ? "output" : "input";
  if (dot == std::string::npos)
    throw DiagramError(located_error(origin, "'" + shown(ref) + "' must name one " + role +
                                                 " port of block '" + shown(block_name) + "' as '" +
                                                 shown(block_name) + ".port' (its " + role +
                                                 "s: " + join_or_none(wanted) + ")"));
  const std::string port = ref.substr(dot + 1);
  if (std::find(other.begin(), other.end(), port) != other.end())
    throw DiagramError(located_error(
        origin, "'" + shown(ref) + "' is an " + (output ? "input" : "output") +
                    ", but a connection " + (output ? "starts at an output" : "ends at an input") +
                    " (" + role + "s of '" + shown(block_name) + "': " + join_or_none(wanted) +
                    ")"));
  throw DiagramError(located_error(origin, "block '" + shown(block_name) + "' has no " + role +
                                               " port '" + shown(port) + "' (its " + role +
                                               "s: " + join_or_none(wanted) + ")"));
}

}  // namespace

Drivers resolve_connections(const std::vector<DiagramEntry>& entries, const EntryNames& names,
                            const std::vector<DiagramConnection>& connections) {
  const EntryIndex index(entries, names);
  Drivers drivers(entries.size());
  // Which connection drives each input, for the error of an input connected twice.
  std::vector<std::vector<const DiagramConnection*>> driven_by(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    drivers[i].assign(entries[i].block->input_ports().size(), PortId{});
    driven_by[i].assign(entries[i].block->input_ports().size(), nullptr);
  }
  auto label = [&](PortId id, bool output) { return port_label(entries, id, output); };
  for (const auto& c : connections) {
    const PortId src = index.resolve(c.from, true, c.origin);
    const PortId dst = index.resolve(c.to, false, c.origin);
    const int w_src = entries[src.entry].block->output_ports()[src.port].width;
    const int w_dst = entries[dst.entry].block->input_ports()[dst.port].width;
    if (w_src != w_dst)
      throw DiagramError(located_error(
          c.origin, "width mismatch: " + label(src, true) + " has width " + std::to_string(w_src) +
                        " but " + label(dst, false) + " expects " + std::to_string(w_dst)));
    PortId& slot = drivers[dst.entry][dst.port];
    if (slot.entry >= 0)
      throw DiagramError(located_error(
          c.origin, "input " + label(dst, false) + " is connected twice: from " +
                        label(slot, true) + " (" + driven_by[dst.entry][dst.port]->origin.text() +
                        ") and from " + label(src, true)));
    slot = src;
    driven_by[dst.entry][dst.port] = &c;
  }
  return drivers;
}

void check_unconnected_inputs(const std::vector<DiagramEntry>& entries, const Drivers& drivers) {
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (std::size_t k = 0; k < drivers[i].size(); ++k)
      if (drivers[i][k].entry < 0) {
        const DiagramEntry& e = entries[i];
        if (e.is_port)
          throw DiagramError(located_error(e.origin, e.description + " is not connected"));
        throw DiagramError(located_error(
            e.origin, "input " +
                          port_label(entries, {static_cast<int>(i), static_cast<int>(k)}, false) +
                          " is not connected"));
      }
}

}  // namespace flotilla
