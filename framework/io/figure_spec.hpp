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
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla {

// Checks the structure of a "figures" section; throws DiagramError naming the path.
void validate_figures(const Json& figures, const std::string& where);

}  // namespace flotilla
