#pragma once
// Assembles a diagram from leaf blocks, subsystem ports and connections, then
// builds it into a System in four stages:
//   1. resolve connections (wiring.hpp): each "block.port" to a port, widths checked,
//      inputs connected twice reported;
//   2. check that every input is connected (wiring.hpp);
//   3. schedule (schedule.hpp): the execution order and the initialisation order,
//      reporting an algebraic or initialisation loop by every port of its cycle;
//   4. lay out the buffers (buffer_layout.hpp): offsets, sample times, signal names,
//      subsystem ports removed.
//
// Names are flat paths: a subsystem instance "vessel1" contributes blocks
// "vessel1/kinetics", ... The JSON loader flattens subsystems into one builder;
// C++ users may call it directly:
//
//   DiagramBuilder b;
//   b.add("src", std::make_unique<blocks::Sine>(...));
//   b.add("gain", std::make_unique<blocks::Gain>(2.0, 1));
//   b.connect("src.y", "gain.u");
//   System system = std::move(b).build();
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "framework/engine/block.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/flat_diagram.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

class DiagramBuilder {
 public:
  // Adds a leaf block. `origin` says where it was declared (for error messages).
  // `type` is its registered type name, if any (for descriptions).
  // `state_options` (atol, nonnegative) apply to its continuous states.
  Block& add(const std::string& name, std::unique_ptr<Block> block, SourceLocation origin = {},
             std::string type = "", StateOptions state_options = {});
  // Adds a subsystem port: a pass-through "name" with input "u" and output "y" of
  // the given width, removed when the diagram is built (its consumers read its driver).
  // `description` names it in errors, e.g. "input port 'u' of subsystem 'vessel1'".
  void add_port(const std::string& name, int width, std::string description, SourceLocation origin);
  // Connects output "block.port" to input "block.port" ("block" alone where the block
  // has one port of that direction).
  void connect(std::string from, std::string to, SourceLocation origin = {});

  // Throws DiagramError for unknown blocks or ports, width mismatches, inputs left
  // unconnected or connected twice, algebraic and initialisation loops, buffers too
  // large, and blocks with both continuous state and a sample time.
  System build() &&;

 private:
  std::vector<DiagramEntry> entries_;
  EntryNames entry_index_;  // by name: duplicates found in O(1), connections resolved
  std::vector<DiagramConnection> connections_;
};

}  // namespace flotilla
