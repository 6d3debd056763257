#pragma once
// Errors that Flotilla reports to its users.
//
// Every error a user can cause (a bad file, bad wiring, a failed solve) is an
// exception derived from flotilla::Error, whose message already names where the
// problem is (file, JSON path, block and port) and what was expected. The
// command line catches Error, prints what(), and exits with code 2. A message's
// control characters and invalid UTF-8 are escaped and its overlong words shortened
// (message_text, framework/engine/message_text.hpp), whatever names it quotes.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/engine/message_text.hpp"

namespace flotilla {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message_text(message)) {}
  explicit Error(const char* message) : Error(std::string(message)) {}
};

// Where in the diagram's files something was declared: a file and a JSON pointer into it
// ("diagrams/a.json", "/blocks/3/params/gain"; "" for the whole document).
struct SourceLocation {
  std::string file;
  std::string pointer;

  bool empty() const { return file.empty() && pointer.empty(); }
  // "diagrams/a.json: /blocks/3" (the parts that are there).
  std::string text() const;
  // The same place, deeper: {file, pointer + suffix}.
  SourceLocation operator/(const std::string& suffix) const { return {file, pointer + suffix}; }
};

// The subsystem instance through which an error's file was reached: its full name
// ("vessel1") and where that instance is declared.
struct InstanceFrame {
  std::string instance;
  SourceLocation declared;
};

// A problem with the description of a diagram: its file, its parameters, its wiring.
// It carries where (a SourceLocation, when the problem is at one place of one file) and
// through which subsystem instances that file was reached, innermost first; what() is
// "file: pointer: message" followed by a line per instance.
class DiagramError : public Error {
 public:
  // A problem located by its message alone (or nowhere in particular).
  explicit DiagramError(const std::string& message);
  DiagramError(SourceLocation where, const std::string& message);

  const std::optional<SourceLocation>& location() const { return location_; }
  const std::string& message() const { return message_; }  // without location and instances
  const std::vector<InstanceFrame>& instances() const { return instances_; }

  // Adds the instance that brought the erring file in (called as the error leaves it).
  void add_instance(InstanceFrame frame);
  // Locates an error raised without a location (by Params, a block, the builder's loop
  // check) in the file being loaded; an error with a location keeps it.
  void locate_if_unlocated(SourceLocation where);

  const char* what() const noexcept override { return text_.c_str(); }

 private:
  void compose();

  std::optional<SourceLocation> location_;
  std::string message_;
  std::vector<InstanceFrame> instances_;
  std::string text_;
};

// What an integrator knew when it failed, for naming the states behind the failure.
struct FailedStep {
  std::vector<double> state;            // the last state it reached (at time())
  std::vector<double> weighted_errors;  // per state: local error estimate * error weight
  double step = 0.0;                    // the last step it tried
  bool step_too_small = false;          // the step fell to the minimum (or below roundoff)
  bool rhs_not_finite = false;          // the right-hand side kept giving inf or nan
};

// The integration failed (solver error, non-finite state); the message gives time and
// reason, failed_step() what the integrator knew (empty vectors where it knew nothing).
class SolverError : public Error {
 public:
  SolverError(const std::string& message, double time, FailedStep failed = {})
      : Error(message), time_(time), failed_(std::move(failed)) {}
  double time() const { return time_; }
  const FailedStep& failed_step() const { return failed_; }

 private:
  double time_;
  FailedStep failed_;
};

}  // namespace flotilla
