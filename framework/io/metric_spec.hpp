#pragma once
// The "metrics" section of a diagram, parsed and checked: a diagram's "metrics" section names
// them, with an operation over a time window of one or more logged columns:
//
//   "metrics": {
//     "z1_final":  {"op": "final", "column": "z1norm"},
//     "eF_max_last20": {"op": "max", "column": "eF", "last": 20},
//     "tau_peak":  {"op": "max_abs", "columns": [["tau1_u", "tau1_v", "tau1_r"], ...]},
//     "tau_tv":    {"op": "total_variation", "columns": [["tau1_u", "tau1_v", "tau1_r"], ...]},
//     "f1_rms_error": {"op": "rms_error", "columns": [["fhat1_u", "f1_u"], ...], "last": 20}
//   }
//
// Operations on one column: final, max, min, max_abs, mean, rms (root mean square),
// total_variation (sum of |c[k+1] - c[k]| over the grid). On a group of columns
// (an array): total_variation sums over the group (the l1 variation of a vector),
// rms_error takes two columns a, b and gives rms(a - b), rms_norm gives the root mean
// square of the vector's Euclidean norm; the others give one value per column.
// "column" gives one result, "columns" a list of them. The window is [from, to]
// ("from", "to" in seconds) or the last T seconds ("last": T); default the whole run.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"

namespace flotilla {
enum class MetricOp {
  kFinal,
  kMax,
  kMin,
  kMaxAbs,
  kMean,
  kRms,
  kTotalVariation,
  kRmsError,
  kRmsNorm
};

struct MetricSpec {
  std::string name;
  MetricOp op = MetricOp::kFinal;
  Json columns;       // a column name, a group (array of names), or (when list) an array of those
  bool list = false;  // "columns" (a list of results) rather than "column"
  std::optional<double> from, to, last;
  std::vector<std::string> labels;  // optional row labels of a list, for tables
  std::string description;
};

// Parses a "metrics" section (at `where`); throws DiagramError at the offending value.
std::vector<MetricSpec> parse_metrics(const Json& section, const SourceLocation& where);

// The columns a set of metrics reads (to check them against a log).
std::vector<std::string> metric_columns(const std::vector<MetricSpec>& metrics);

// Checks that every column the metrics read is one of the `logged` columns; throws
// DiagramError at the metric (`where` locates the section).
void check_metric_columns(const std::vector<MetricSpec>& metrics,
                          const std::set<std::string>& logged, const SourceLocation& where);

}  // namespace flotilla
