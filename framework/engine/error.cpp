#include "framework/engine/error.hpp"

namespace flotilla {

std::string SourceLocation::text() const {
  if (pointer.empty()) return file;
  if (file.empty()) return pointer;
  return file + ": " + pointer;
}

DiagramError::DiagramError(const std::string& message) : Error(message), message_(message) {
  compose();
}

DiagramError::DiagramError(SourceLocation where, const std::string& message)
    : Error(message), location_(std::move(where)), message_(message) {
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

void DiagramError::compose() {
  text_ = location_ && !location_->empty() ? location_->text() + ": " + message_ : message_;
  for (const auto& frame : instances_)
    text_ += "\n  in subsystem instance '" + frame.instance + "' (" + frame.declared.text() + ")";
}

}  // namespace flotilla
