#pragma once
// What a run of a formation diagram records (docs/formations.md, "Log, metrics, figures"):
// the `log` section's columns, the `metrics` computed from them and the `figures` that
// `flotilla compare` draws; for every vessel (the full log) or a few columns (the summary).
#include "framework/engine/params.hpp"

namespace flotilla::generators {

// Every vessel, in formation.json's columns and order.
Json full_log(int vessels);
// The leader, vessel 1's pose, the formation errors and vessel 1's ||W_hat_dot||_L2.
Json summary_log();

// formation.json's metrics for every vessel, over full_log's columns.
Json full_metrics(int vessels);
// The tracking metrics and vessel 1's ||W_hat_dot||_L2, over summary_log's columns.
Json summary_metrics();

// The figures `trajectories` and `tracking` for the variants adaptation and information.
Json full_figures(int vessels);

}  // namespace flotilla::generators
