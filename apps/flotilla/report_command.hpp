#pragma once
// `flotilla report DIR`: DIR/report.html for a folder that run, compare or sweep wrote
// (docs/report.md); `--report` on those commands writes it after them.
#include <CLI/CLI.hpp>
#include <string>

#include "framework/studies/report.hpp"

namespace flotilla::cli {

struct ReportCommandOptions {
  std::string directory;
  ReportOptions report;

  void add_to(CLI::App& app);
};

// Writes DIR/report.html and says so; returns the exit code.
int report_command(const ReportCommandOptions& options);

// After `run --report`, `compare --report` or `sweep --report`: the report of `directory`
// (of a run that failed too: its .partial files). Returns `code`, or 2 when the report
// cannot be written (its error printed).
int write_report_after(const std::string& directory, int code);

}  // namespace flotilla::cli
