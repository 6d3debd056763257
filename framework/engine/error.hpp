#pragma once
// Errors that Flotilla reports to its users.
//
// Every error a user can cause (a bad file, bad wiring, a failed solve) is an
// exception derived from flotilla::Error, whose message already names where the
// problem is (file, JSON path, block and port) and what was expected. The
// command line catches Error, prints what(), and exits with code 2.
#include <stdexcept>
#include <string>

namespace flotilla {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem with the description of a diagram: its file, its parameters, its wiring.
class DiagramError : public Error {
 public:
  using Error::Error;
};

// The integration failed (solver error, non-finite state); the message gives time and reason.
class SolverError : public Error {
 public:
  SolverError(const std::string& message, double time) : Error(message), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

}  // namespace flotilla
