#pragma once
// Ctrl-C during a run from Python. The run integrates with the GIL released; at its
// progress points (every output time and sample hit) the watch takes the GIL at most
// every 50 ms of wall time to let Python run its signal handlers (PyErr_CheckSignals).
// A handler that raises (SIGINT's raises KeyboardInterrupt) stops the run at its next
// segment (RunOptions::interrupt) with the log kept; the exception is kept to be raised
// after the run, with the partial result attached.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>

namespace flotilla::python {

class SignalWatch {
 public:
  // Called with the GIL released, from the thread that runs (Python's main thread for the
  // handlers to run at all: elsewhere PyErr_CheckSignals does nothing).
  void poll() {
    if (interrupted_.load()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_poll_) return;
    next_poll_ = now + std::chrono::milliseconds(50);
    pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() == 0) return;
    PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
    PyErr_Fetch(&type, &value, &traceback);
    PyErr_NormalizeException(&type, &value, &traceback);
    if (traceback != nullptr && value != nullptr) PyException_SetTraceback(value, traceback);
    raised_ = pybind11::reinterpret_steal<pybind11::object>(value);
    Py_XDECREF(type);
    Py_XDECREF(traceback);
    interrupted_.store(true);
  }

  const std::atomic<bool>* flag() const { return &interrupted_; }
  // What a signal handler raised during the run (None if nothing); needs the GIL.
  pybind11::object raised() const { return raised_ ? raised_ : pybind11::none(); }

 private:
  std::atomic<bool> interrupted_{false};
  std::chrono::steady_clock::time_point next_poll_{};
  pybind11::object raised_;
};

}  // namespace flotilla::python
