#pragma once
// What a sweep writes: DIR/cases.csv (one row per case: its settings, status and metrics),
// DIR/summary.json and DIR/summary.md (per group of cases that differ only in the seed:
// count, mean, standard deviation, minimum and maximum of each metric over its
// completed cases), DIR/sweep.json (the run: cases, failures, ranks, wall time).
#include <string>
#include <vector>

#include "framework/studies/sweep_runner.hpp"
#include "framework/studies/sweep_spec.hpp"

namespace flotilla {

struct SweepRunInfo {
  int ranks = 1;
  double wall_seconds = 0.0;
};

// The CSV text of cases.csv; `results` in case order. Depends only on the cases' settings
// and numbers (no timings), so a serial run and an MPI run give the same bytes.
std::string cases_csv(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                      const std::vector<CaseResult>& results);

Json sweep_summary(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                   const std::vector<CaseResult>& results);
std::string summary_markdown(const SweepSpec& spec, const Json& summary);

// Writes the four files into `directory` (each through a .partial file moved into place,
// sweep.json last), and removes what an interrupted sweep left there (below).
void write_sweep_outputs(const std::string& directory, const SweepSpec& spec,
                         const std::vector<SweepCase>& cases,
                         const std::vector<CaseResult>& results, const SweepRunInfo& info);

// For a sweep that was interrupted: DIR/cases.csv.partial (the cases done, `results`, in
// case order) and DIR/sweep.json.partial (status "interrupted", how many cases were done),
// next to the previous complete sweep's files, which stay untouched.
void write_interrupted_sweep_outputs(const std::string& directory, const SweepSpec& spec,
                                     const std::vector<SweepCase>& cases,
                                     const std::vector<CaseResult>& results,
                                     const SweepRunInfo& info);

}  // namespace flotilla
