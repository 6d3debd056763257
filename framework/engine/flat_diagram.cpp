#include "framework/engine/flat_diagram.hpp"

namespace flotilla {

std::string port_label(const std::vector<DiagramEntry>& entries, PortId id, bool output) {
  const Block& b = *entries[id.entry].block;
  return entries[id.entry].name + "." +
         (output ? b.output_ports()[id.port].name : b.input_ports()[id.port].name);
}

DiagramError located_error(const SourceLocation& origin, const std::string& message) {
  return origin.empty() ? DiagramError(message) : DiagramError(origin, message);
}

}  // namespace flotilla
