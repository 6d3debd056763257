#include "framework/engine/run_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

// Two event times within 1e-12 relative are one event (simulator.cpp); a period or an
// output interval must be well above that, or its events merge and time stalls (at
// t = 1e17 a period of 1 is below the spacing of doubles: t + 1 == t).
constexpr double kTimeResolution = 1e-10;

// A count for a message: exact while it is an integer a double holds, else 3 digits.
std::string count_text(double n) {
  if (n < 1e15) return std::to_string(static_cast<long long>(n));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", n);
  return buffer;
}

std::string horizon(const SolverSettings& s) {
  return "[" + format_number(s.start_time) + ", " + format_number(s.final_time) + "]";
}

double time_scale(const SolverSettings& s) {
  return std::max({1.0, std::fabs(s.start_time), std::fabs(s.final_time)});
}

// The hits of one rate over [t_start, t_final].
double rate_hits(const SampleTime& rate, const SolverSettings& s) {
  const double first = std::max(s.start_time, rate.offset);
  if (first > s.final_time) return 0.0;
  return std::floor((s.final_time - first) / rate.period) + 1.0;
}

// The first block of rate `index`, as "block 'name' (file: /blocks/3)".
std::string block_of_rate(const System& system, int index) {
  for (const SystemBlock& b : system.blocks())
    if (b.sample_time_index == index)
      return "block '" + b.name + "'" + (b.origin.empty() ? "" : " (" + b.origin + ")");
  return "a block";
}

void check_rates(const System& system, const SolverSettings& s, double max_hits) {
  const auto& rates = system.sample_times();
  double hits = 0.0;
  int densest = -1;
  for (std::size_t r = 0; r < rates.size(); ++r) {
    hits += rate_hits(rates[r], s);
    if (densest < 0 || rates[r].period < rates[densest].period) densest = static_cast<int>(r);
  }
  if (hits > max_hits)
    throw SolverSettingError("", block_of_rate(system, densest) + ": sample time " +
                                     format_number(rates[densest].period) + " gives " +
                                     count_text(hits) + " sample hits over " + horizon(s) +
                                     " (all rates); at most " + count_text(max_hits) +
                                     " (--max-hits)");
}

// Periods and the output interval that time cannot resolve over the horizon (checked
// after the counts, which name a tiny period more usefully when they are exceeded).
void check_resolution(const System& system, const SolverSettings& s) {
  const double resolution = kTimeResolution * time_scale(s);
  const auto& rates = system.sample_times();
  for (std::size_t r = 0; r < rates.size(); ++r)
    if (rates[r].period < resolution)
      throw SolverSettingError("", block_of_rate(system, static_cast<int>(r)) + ": sample time " +
                                       format_number(rates[r].period) +
                                       " is below the resolution of time over " + horizon(s) +
                                       " (at least " + format_number(resolution) + ")");
  if (s.output_interval < resolution)
    throw SolverSettingError("output_interval", format_number(s.output_interval) +
                                                    " is below the resolution of time over " +
                                                    horizon(s) + " (at least " +
                                                    format_number(resolution) + ")");
}

// Rows and bytes grow with the horizon over the interval: the one to blame is a smaller
// interval than the default, else the horizon.
std::string rows_key(const SolverSettings& s) {
  return s.output_interval < SolverSettings{}.output_interval ? "output_interval" : "t_final";
}

std::string setting_value(const SolverSettings& s, const std::string& key) {
  return format_number(key == "output_interval" ? s.output_interval : s.final_time);
}

}  // namespace

RunEstimate estimate_run(const System& system, const SolverSettings& s,
                         std::size_t logged_columns) {
  RunEstimate e;
  for (const SampleTime& rate : system.sample_times()) e.hits += rate_hits(rate, s);
  e.rows = std::floor((s.final_time - s.start_time) / s.output_interval) + 1.0;
  e.log_bytes = e.rows * (static_cast<double>(logged_columns) + 1.0) * kLogBytesPerValue;
  return e;
}

void check_run_limits(const System& system, const SolverSettings& s, std::size_t logged_columns,
                      const RunLimits& limits) {
  const RunEstimate e = estimate_run(system, s, logged_columns);
  if (e.rows > limits.max_rows) {
    const std::string key = rows_key(s);
    throw SolverSettingError(key, setting_value(s, key) + " gives " + count_text(e.rows) +
                                      " output rows over " + horizon(s) + "; at most " +
                                      count_text(limits.max_rows) + " (--max-rows)");
  }
  if (e.log_bytes > limits.max_log_bytes) {
    // Many rows of few columns: the rows' setting; else the columns that "log" selects.
    const bool columns = static_cast<double>(logged_columns) + 1.0 > e.rows;
    const std::string key = columns ? "log" : rows_key(s);
    throw SolverSettingError(key, (columns ? "" : setting_value(s, key) + " gives ") +
                                      count_text(e.rows) + " rows x " +
                                      count_text(static_cast<double>(logged_columns) + 1.0) +
                                      " columns (with time), about " + count_text(e.log_bytes) +
                                      " bytes of log; at most " + count_text(limits.max_log_bytes) +
                                      " (--max-log-bytes)");
  }
  check_rates(system, s, limits.max_hits);
  check_resolution(system, s);
}

}  // namespace flotilla
