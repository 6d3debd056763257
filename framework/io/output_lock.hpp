#pragma once
// An output folder in use by one run at a time: flock(2) on DIR/.flotilla.lock, held while
// the OutputLock lives. The kernel releases it when the process ends, however it ends
// (kill -9 included), so a lock is never left behind; the file itself stays (removing it
// would let two runs lock two different files).
#include <string>

namespace flotilla {

class OutputLock {
 public:
  static constexpr const char* kFileName = ".flotilla.lock";

  // Creates `directory` (and its parents) and locks it. Throws Error naming the folder and
  // the lock file when another process holds it (with that process's id), or when the
  // folder cannot be made or the lock file cannot be opened.
  explicit OutputLock(const std::string& directory);
  ~OutputLock();
  OutputLock(OutputLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock& operator=(OutputLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace flotilla
