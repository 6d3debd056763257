#include "apps/flotilla/interrupts.hpp"

#include <csignal>

namespace flotilla::cli {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
}

}  // namespace

const std::atomic<bool>* catch_interrupts() {
  struct sigaction action = {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write or read in progress goes on
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal ignored when flotilla starts stays ignored (nohup's SIGHUP, the SIGINT of a
    // shell's background job).
    struct sigaction previous = {};
    if (sigaction(signal, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    sigaction(signal, &action, nullptr);
  }
  return &g_interrupted;
}

}  // namespace flotilla::cli
