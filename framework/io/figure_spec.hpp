#pragma once
// The "figures" section of a diagram, checked (drawn by framework/studies/figures.hpp). A diagram's
// "figures" section maps a variant name to its figures:
//
//   "figures": {"adaptation": [
//     {"name": "fig8_inputs", "title": "Control inputs of vessel 1", "size": [1200, 800],
//      "layout": [3, 2],
//      "panels": [
//        {"title": "tau_u, first 5 s", "xlabel": "t [s]", "ylabel": "N", "xrange": [0, 5],
//         "series": [{"choice": "ndsc", "x": "time", "y": "tau1_u", "title": "NDSC"},
//                    {"choice": "pndsc", "x": "time", "y": "tau1_u", "title": "PNDSC"}]}]}]}
//
// A panel takes title, xlabel, ylabel, xrange, yrange, aspect ("equal"), key (gnuplot
// key position or "off"), choice (the default run of its series); a series takes x, y
// (logged columns), choice, title, offset (subtracted from y), style ("lines",
// "dashed", "dotted", "points") and width.
#include <set>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/params.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla {

// Checks the structure of a "figures" section (at `where`); throws DiagramError at the
// offending value.
void validate_figures(const Json& figures, const SourceLocation& where);

// Checks a validated "figures" section against the diagram: each key names one of its
// `variants`, each series' choice is a choice of that variant, and its x and y are `logged`
// columns.
void check_figures_against(const Json& figures, const std::vector<VariantInfo>& variants,
                           const std::set<std::string>& logged, const SourceLocation& where);

}  // namespace flotilla
