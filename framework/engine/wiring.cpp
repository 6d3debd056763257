#include "framework/engine/wiring.hpp"

#include <algorithm>
#include <string>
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
  explicit EntryIndex(const std::vector<DiagramEntry>& entries) : entries_(entries) {
    for (std::size_t i = 0; i < entries.size(); ++i)
      index_.emplace(entries[i].name, static_cast<int>(i));
  }

  // Resolves "block.port" (or "block" for a block with one port of that direction) to
  // a port of the given direction.
  PortId resolve(const std::string& ref, bool output, const SourceLocation& origin) const;

 private:
  const std::vector<DiagramEntry>& entries_;
  std::unordered_map<std::string, int> index_;
};

PortId EntryIndex::resolve(const std::string& ref, bool output,
                           const SourceLocation& origin) const {
  const auto dot = ref.rfind('.');
  const std::string block_name = dot == std::string::npos ? ref : ref.substr(0, dot);
  auto it = index_.find(block_name);
  if (it == index_.end())
    throw DiagramError(
        located_error(origin, "unknown block '" + shown(block_name) + "' in '" + shown(ref) + "'"));
  const Block& b = *entries_[it->second].block;
  const auto outs = names_of(b.output_ports());
  const auto ins = names_of(b.input_ports());
  const auto& wanted = output ? outs : ins;
  const auto& other = output ? ins : outs;
  const char* role = output ? "output" : "input";
  if (dot == std::string::npos) {
    if (wanted.size() == 1) return {it->second, 0};
    throw DiagramError(located_error(origin, "'" + shown(ref) + "' must name one " + role +
                                                 " port of block '" + shown(block_name) + "' as '" +
                                                 shown(block_name) + ".port' (its " + role +
                                                 "s: " + join_or_none(wanted) + ")"));
  }
  const std::string port = ref.substr(dot + 1);
  for (std::size_t k = 0; k < wanted.size(); ++k)
    if (wanted[k] == port) return {it->second, static_cast<int>(k)};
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

Drivers resolve_connections(const std::vector<DiagramEntry>& entries,
                            const std::vector<DiagramConnection>& connections) {
  const EntryIndex index(entries);
  Drivers drivers(entries.size());
  std::vector<std::vector<SourceLocation>> driver_origin(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    drivers[i].assign(entries[i].block->input_ports().size(), PortId{});
    driver_origin[i].assign(entries[i].block->input_ports().size(), SourceLocation{});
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
                        label(slot, true) + " (" + driver_origin[dst.entry][dst.port].text() +
                        ") and from " + label(src, true)));
    slot = src;
    driver_origin[dst.entry][dst.port] = c.origin;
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
