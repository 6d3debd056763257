#pragma once
// `flotilla report DIR`: one self-contained HTML page (DIR/report.html) for a folder that
// `flotilla run`, `compare` or `sweep` wrote: the diagram drawn by Graphviz, every logged
// signal as an interactive plot (uPlot), the run's settings and statistics, a comparison's
// metrics side by side, a sweep's metrics against its parameters (docs/report.md).
#include <cstdint>
#include <string>

#include "framework/io/json_file.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

// The most bytes of logs (signals.csv, cases.csv) one report inlines: a browser holds the
// page, its data and the plots' arrays in memory at once.
inline constexpr std::uintmax_t kMaxReportDataBytes = 256ull * 1024 * 1024;
// Diagrams of more blocks than this are not drawn (Graphviz's layout grows faster than
// linearly); the report says so and lists the blocks instead.
inline constexpr std::size_t kDefaultMaxDrawnBlocks = 2000;

struct ReportOptions {
  std::string diagram;  // the diagram file, when not the one run.json names ("" = that one)
  std::size_t max_drawn_blocks = kDefaultMaxDrawnBlocks;
  std::uintmax_t max_data_bytes = kMaxReportDataBytes;
};

struct ReportResult {
  std::string path;  // DIR/report.html
  std::string kind;  // "run", "compare" or "sweep"
  std::uintmax_t bytes = 0;
};

// The report's data: what the page shows, as one JSON document (the folder's files, the
// diagram's blocks and its SVG). Throws DiagramError naming the folder or file for a folder
// that no command wrote, a malformed file, data above kMaxReportDataBytes, or a diagram
// that cannot be loaded or drawn.
Json report_model(const std::string& directory, const ReportOptions& options);

// The page: `model` and the embedded scripts and styles in one HTML document.
std::string report_html(const Json& model);

// Writes DIR/report.html atomically (a failure keeps the previous report).
ReportResult write_report(const std::string& directory, const ReportOptions& options);

// The diagram part of the model (blocks, ports, parameters as written, logged columns,
// conditions, the drawing as SVG; Graphviz runs in `scratch_dir`).
Json report_diagram(const std::string& file, const LoadOptions& options,
                    std::size_t max_drawn_blocks, const std::string& scratch_dir);

}  // namespace flotilla
