#pragma once
// Loads a JSON diagram file (docs/diagram-format.md; schema/diagram.schema.json):
// its parameters, blocks, subsystems (other files, with parameters bound per
// instance), variants, connections, log and solver sections, and builds it.
//
// Every error names the file, the JSON path of the offending value
// ("diagrams/a.json: /blocks/3/params/gain: ...") and what was expected.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/params.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/engine/system.hpp"
#include "framework/io/metric_spec.hpp"

namespace flotilla {

struct LoadOptions {
  // Variant choices by variant name ("adaptation") or by path ("vessel1/adaptation");
  // these win over the file's defaults and the instances' bindings.
  std::map<std::string, std::string> variants;
  // Values for the top-level file's parameters.
  std::map<std::string, Json> parameters;
};

struct VariantInfo {
  std::string path;    // e.g. "vessel1/adaptation" ("adaptation" at top level)
  std::string name;    // e.g. "adaptation"
  std::string choice;  // the active choice
  std::vector<std::string> choices;
  std::string origin;  // file and JSON path of its declaration
};

struct LoadedDiagram {
  std::string file;
  std::string name;
  std::string description;
  System system;
  SolverSettings solver;
  std::vector<std::pair<std::string, std::string>> log;  // column -> flattened signal reference
  std::vector<VariantInfo> variants;                     // every active variant, in file order
  Json parameters = Json::object();                      // the top-level parameters, evaluated
  std::vector<MetricSpec> metrics;                       // what a run reports (metrics.json)
  Json figures = Json::object();                         // figures of comparisons, by variant
};

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options = {});

// Reads and parses a JSON file (nesting limited); DiagramError with line and column.
Json read_json_file(const std::string& path);

// Parses a command-line value: JSON if it parses ("3", "[1,2]"), else an expression ("2*pi").
Json parse_command_line_value(const std::string& text);

}  // namespace flotilla
