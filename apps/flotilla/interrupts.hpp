#pragma once
// SIGINT, SIGTERM and SIGHUP stop a run, a comparison or a sweep cleanly: the handler only
// sets a flag, which the runs check between integration segments (RunOptions::interrupt)
// and the sweep between cases. What was written is then marked partial, next to the
// previous complete output (docs/output-folders.md).
#include <atomic>

namespace flotilla::cli {

// Installs the handlers (a signal that was ignored stays ignored) and returns the flag
// they set.
const std::atomic<bool>* catch_interrupts();

}  // namespace flotilla::cli
