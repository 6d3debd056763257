#include "framework/io/loaded_diagram.hpp"

#include <set>

#include "framework/engine/log_columns.hpp"
#include "framework/io/figure_spec.hpp"

namespace flotilla {

// Log references are checked once the system is built, so that a bad one is a load error.
void check_log_references(const LoadedDiagram& out) {
  for (const auto& [column, reference] : out.log) {
    try {
      out.system.signal(reference);
    } catch (const DiagramError& e) {
      throw DiagramError(SourceLocation{out.file, "/log/" + column}, e.what());
    }
  }
  std::set<std::string> logged{"time"};
  for (const auto& c : resolve_log(out.system, out.log)) logged.insert(c.name);
  check_figures_against(out.figures, out.variants, logged, {out.file, "/figures"});
  check_metric_columns(out.metrics, logged, {out.file, "/metrics"});
}

}  // namespace flotilla
