#pragma once
// The blocks of one diagram file as its connections and log see them (leaf blocks,
// Inport/Outport blocks, subsystem instances with their exported ports), the resolution of
// the references "block.port" in that file to the flat names of the built diagram
// ("vessel1/kinetics.nu"), and the bindings of a subsystem instance (its "params" and
// "variants", checked against the subsystem file).
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {

// What a block name of a file stands for.
struct LocalBlock {
  enum class Kind { kLeaf, kInport, kOutport, kSubsystem };
  Kind kind = Kind::kLeaf;
  std::string pointer;               // JSON pointer of its declaration
  std::vector<std::string> inports;  // for subsystems: their ports
  std::vector<std::string> outports;
  std::string file;  // for subsystems
};

// The blocks of one file by name.
using LocalBlocks = std::map<std::string, LocalBlock>;

// Where a connection's endpoint is written: the connection and its member ("/from",
// "/to/2"), joined only for an error (a diagram of 10^5 connections makes none).
struct EndpointAt {
  const SourceLocation& connection;
  std::string_view member;

  SourceLocation location() const { return connection / std::string(member); }
};

// The flat name of the port that `ref` ("block.port" or "block") names in a file whose
// instance path is `prefix`: an output if `source`, else an input; `at` locates ref.
std::string resolve_endpoint(const LocalBlocks& locals, const std::string& ref, bool source,
                             const EndpointAt& at, const std::string& prefix);

// The signal that a log entry of the top-level file names: a subsystem's exported output
// or an Inport/Outport becomes the flat signal behind it; others are left to the System.
std::string resolve_log_reference(const LocalBlocks& locals, const std::string& ref,
                                  const SourceLocation& at);

// The file of a subsystem instance: `relative` to the file that declares it.
std::string subsystem_file(const std::string& including_file, const std::string& relative);

// The choices an instance binds ({variant: choice}); `at` locates the instance.
std::map<std::string, std::string> variant_bindings(const Json& instance, const SourceLocation& at);

// Checks that the subsystem file `root` declares each parameter and variant the instance
// at `at` binds.
void check_bindings(const Json& root, const std::string& file, const Json& parameters,
                    const std::map<std::string, std::string>& variants, const SourceLocation& at);

// How an Inport or Outport block `name` of the file at instance path `prefix` is named in
// errors ("input port 'u' of subsystem 'vessel1'").
std::string port_description(const std::string& name, bool input, const std::string& prefix);

}  // namespace flotilla
