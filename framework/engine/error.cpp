#include "framework/engine/error.hpp"

namespace flotilla {

std::string SourceLocation::text() const {
  if (pointer.empty()) return file;
  if (file.empty()) return pointer;
  return file + ": " + pointer;
}

DiagramError::DiagramError(const std::string& message) : Error(message), message_(Error::what()) {
  compose();
}

DiagramError::DiagramError(SourceLocation where, const std::string& message)
    : Error(message), location_(std::move(where)), message_(Error::what()) {
  compose();
}

void DiagramError::add_instance(InstanceFrame frame) {
  instances_.push_back(std::move(frame));
  compose();
}

void DiagramError::locate_if_unlocated(SourceLocation where) {
  if (location_) return;
  location_ = std::move(where);
  compose();
}

// The location and the instances are escaped as the message is (a path or a JSON key may
// hold any character); the lines of the instances stay lines.
void DiagramError::compose() {
  text_ = location_ && !location_->empty() ? message_text(location_->text()) + ": " + message_
                                           : message_;
  for (const auto& frame : instances_)
    text_ += "\n  in subsystem instance '" + shown(frame.instance) + "' (" +
             message_text(frame.declared.text()) + ")";
}

}  // namespace flotilla
