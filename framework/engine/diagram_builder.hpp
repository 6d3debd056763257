#pragma once
// Assembles a diagram from leaf blocks, subsystem ports and connections, then
// builds it: checks every connection and width, finds algebraic loops on the
// port graph (naming every block and port of the cycle), lays out the buffers
// and computes the execution order.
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
#include "framework/engine/system.hpp"

namespace flotilla {

class DiagramBuilder {
 public:
  // Adds a leaf block. `origin` says where it was declared (for error messages).
  // `type` is its registered type name, if any (for descriptions).
  Block& add(const std::string& name, std::unique_ptr<Block> block, SourceLocation origin = {},
             std::string type = "");
  // Adds a subsystem port: a pass-through "name" with input "u" and output "y" of
  // the given width, removed when the diagram is built (its consumers read its driver).
  // `description` names it in errors, e.g. "input port 'u' of subsystem 'vessel1'".
  void add_port(const std::string& name, int width, std::string description, SourceLocation origin);
  // Connects output "block.port" to input "block.port" ("block" alone where the block
  // has one port of that direction).
  void connect(const std::string& from, const std::string& to, SourceLocation origin = {});

  bool has(const std::string& name) const;

  // Throws DiagramError for unknown blocks or ports, width mismatches, inputs left
  // unconnected or connected twice, and algebraic loops.
  System build() &&;

 private:
  struct Entry {
    std::string name;
    SourceLocation origin;
    std::unique_ptr<Block> block;
    std::string type;
    bool is_port = false;
    std::string description;
  };
  struct Connection {
    std::string from;
    std::string to;
    SourceLocation origin;
  };
  std::vector<Entry> entries_;
  std::unordered_map<std::string, int> entry_index_;  // by name: duplicates found in O(1)
  std::vector<Connection> connections_;
};

}  // namespace flotilla
