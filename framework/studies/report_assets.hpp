#pragma once
// The report's browser side, built into the binary (cmake/embed_files.cmake): uPlot's
// script and style (report/node_modules/uplot, pinned by report/package-lock.json) and the
// page's own (report/src/report.js and report.css). `flotilla report` inlines all four.
#include <string_view>

namespace flotilla::report_assets {

std::string_view uplot_script();
std::string_view uplot_style();
std::string_view page_script();
std::string_view page_style();

}  // namespace flotilla::report_assets
