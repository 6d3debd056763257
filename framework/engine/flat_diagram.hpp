#pragma once
// The flattened diagram as DiagramBuilder holds it between add() and the stages of
// build(): the leaf blocks and subsystem ports in the order they were added, the
// connections as written, and ports addressed by index (PortId) once resolved.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "framework/engine/block.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/state_options.hpp"

namespace flotilla {

// A leaf block or a subsystem port (a pass-through that the build removes).
struct DiagramEntry {
  std::string name;
  SourceLocation origin;
  std::unique_ptr<Block> block;
  std::string type;            // registered type name, "" if none
  bool is_port = false;        // a subsystem port
  std::string description;     // for a subsystem port: how errors name it
  StateOptions state_options;  // atol and nonnegative of a leaf's continuous states
};

// A connection as written: output "block.port" to input "block.port".
struct DiagramConnection {
  std::string from;
  std::string to;
  SourceLocation origin;
};

// Port `port` (an input or an output, as the context says) of entry `entry`.
struct PortId {
  int entry = -1;
  int port = -1;
};

// drivers[entry][input]: the output port that feeds that input (entry -1 while unconnected).
using Drivers = std::vector<std::vector<PortId>>;

// The entries' indices by name; a name is found from a view of a reference
// ("block.port") without copying it.
struct EntryNameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
using EntryNames = std::unordered_map<std::string, int, EntryNameHash, std::equal_to<>>;

// "block.port" for an output (output = true) or an input port.
std::string port_label(const std::vector<DiagramEntry>& entries, PortId id, bool output);

// An error at `origin` (where the block or connection was declared), if it is known.
DiagramError located_error(const SourceLocation& origin, const std::string& message);

}  // namespace flotilla
