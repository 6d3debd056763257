#include "apps/flotilla/report_command.hpp"

#include <iostream>
#include <limits>

#include "framework/engine/error.hpp"
#include "framework/engine/message_text.hpp"

namespace flotilla::cli {

void ReportCommandOptions::add_to(CLI::App& app) {
  app.add_option("dir", directory, "a folder written by flotilla run, compare or sweep")
      ->required();
  app.add_option("--diagram", report.diagram,
                 "the diagram to draw (default: the one run.json or summary.json names)")
      ->type_name("FILE");
  app.add_option("--max-drawn-blocks", report.max_drawn_blocks,
                 "draw the diagram only up to this many blocks (Graphviz's layout of more is "
                 "slow); above, the blocks are listed")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::numeric_limits<std::size_t>::max() / 2));
}

namespace {

void say_written(const ReportResult& result) {
  std::cout << "flotilla: wrote " << result.path << " (the " << result.kind << "'s report, "
            << (result.bytes + 512 * 1024) / (1024 * 1024) << " MB; opens offline in a browser)\n";
}

}  // namespace

int report_command(const ReportCommandOptions& options) {
  say_written(write_report(options.directory, options.report));
  return 0;
}

int write_report_after(const std::string& directory, int code) {
  try {
    say_written(write_report(directory, ReportOptions{}));
    return code;
  } catch (const Error& e) {
    std::cerr << "flotilla: error: " << bounded_message(e.what()) << "\n";
    return 2;
  }
}

}  // namespace flotilla::cli
