#include "framework/studies/run_directory.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "framework/engine/error.hpp"
#include "framework/io/csv_sink.hpp"
#include "framework/io/csv_table.hpp"
#include "framework/io/run_output.hpp"
#include "framework/studies/metrics.hpp"

namespace flotilla {

namespace fs = std::filesystem;

std::string command_line_option(const std::string& key) {
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void check_run_limits(const LoadedDiagram& diagram, const SolverSettings& settings,
                      const RunLimits& limits, const OverrideSource& overridden) {
  const std::vector<LogColumn> columns = resolve_log(diagram.system, diagram.log);
  try {
    check_run_limits(diagram.system, settings, columns.size(), limits);
  } catch (const SolverSettingError& e) {
    const std::string& key = e.key();
    if (key.empty()) throw DiagramError(SourceLocation{diagram.file, ""}, e.message());
    if (key == "log") throw DiagramError(SourceLocation{diagram.file, "/log"}, e.message());
    const bool own = key == "t_final" ? settings.final_time == diagram.solver.final_time
                                      : settings.output_interval == diagram.solver.output_interval;
    if (own) throw DiagramError(SourceLocation{diagram.file, "/solver/" + key}, e.message());
    throw DiagramError(SourceLocation{diagram.file, ""}, overridden(key) + " " + e.message());
  }
}

RunResult run_to_directory(const LoadedDiagram& diagram, const SolverSettings& settings,
                           const std::string& directory, const RunOptions& options,
                           const RunLimits& limits) {
  check_run_limits(diagram, settings, limits, command_line_option);
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw Error("cannot create output directory '" + directory + "': " + ec.message());
  const std::vector<LogColumn> columns = resolve_log(diagram.system, diagram.log);
  Simulator simulator(diagram.system, settings);
  // Every file is written under a temporary name and moved into place when complete, so
  // that a reader never sees half a file (a failed or interrupted run's log is complete
  // up to where the run stopped).
  const fs::path dir(directory);
  for (const char* stale : {"signals.csv", "run.json", "metrics.json"}) fs::remove(dir / stale, ec);
  const std::string signals = (dir / "signals.csv").string();
  RunResult result;
  MemorySink memory;  // the log the metrics read, kept only when there are metrics
  {
    CsvSink csv(signals + ".partial");
    if (diagram.metrics.empty()) {
      result = simulator.run(columns, csv, options);
    } else {
      TeeSink both(csv, memory);
      result = simulator.run(columns, both, options);
    }
  }
  move_into_place(signals + ".partial", signals);
  write_json_file((dir / "run.json").string(), run_report(diagram, settings, result));
  if (result.status == RunResult::Status::kCompleted && !diagram.metrics.empty())
    write_json_file((dir / "metrics.json").string(),
                    compute_metrics(diagram.metrics, table_of(memory)));
  return result;
}

}  // namespace flotilla
