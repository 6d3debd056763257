#pragma once
// The work and the output a run may take, estimated before it starts, so that a setting
// cannot make it run for ever or fill the disk: sample hits ((t_final - t_start) / period
// per rate), output rows ((t_final - t_start) / output_interval + 1) and log bytes (rows x
// logged columns x about 24 bytes, the CSV text; the in-memory log of metrics and sweeps
// takes less). Used by run, compare and sweep before they run.
#include <cstddef>

#include "framework/engine/solver_settings.hpp"
#include "framework/engine/system.hpp"

namespace flotilla {

inline constexpr double kDefaultMaxHits = 1e8;
inline constexpr double kDefaultMaxRows = 1e7;
inline constexpr double kDefaultMaxLogBytes = 1e10;  // 10 GB
inline constexpr double kLogBytesPerValue = 24.0;    // "-1.234567890123457e+00," and some

// The limits (the options --max-hits, --max-rows, --max-log-bytes).
struct RunLimits {
  double max_hits = kDefaultMaxHits;
  double max_rows = kDefaultMaxRows;
  double max_log_bytes = kDefaultMaxLogBytes;
};

struct RunEstimate {
  double hits = 0.0;       // discrete sample hits, all rates together
  double rows = 0.0;       // output rows
  double log_bytes = 0.0;  // rows x (logged columns + time) x kLogBytesPerValue
};

RunEstimate estimate_run(const System& system, const SolverSettings& settings,
                         std::size_t logged_columns);

// Throws SolverSettingError when the run would exceed `limits`, or when a period or the
// output interval is below the resolution of time over [t_start, t_final] (t + period
// rounds to t, or to within the tolerance at which two event times are one). key() is the
// setting to blame: "output_interval" or "t_final" (rows, bytes), "log" (bytes, when the
// columns are the cause) or "" (a block's sample time, which the message names with the
// block and where it is declared). The message says the value, the estimate, the limit
// and the option that raises it.
void check_run_limits(const System& system, const SolverSettings& settings,
                      std::size_t logged_columns, const RunLimits& limits);

}  // namespace flotilla
