#pragma once
// What loading a diagram gives (LoadedDiagram: the built System, its solver settings, log,
// variants, parameters, metrics and figures) and what it takes besides the file
// (LoadOptions: the command line's variant choices and parameter values).
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/params.hpp"
#include "framework/engine/solver_settings.hpp"
#include "framework/engine/system.hpp"
#include "framework/io/conditions.hpp"
#include "framework/io/metric_spec.hpp"

namespace flotilla {

class FileCache;

// What a diagram may expand to, so that a file cannot make the loader run away: leaf blocks
// (counted as the subsystem instances are expanded, refused before they are made) and
// subsystem files nested one inside another. A formation of 20,000 vessels has 340,005
// leaf blocks.
inline constexpr std::int64_t kDefaultMaxBlocks = 1'000'000;
inline constexpr std::size_t kMaxSubsystemDepth = 100;

// How messages name the choices and values given to the loader: as the command line's
// options ("--variant adaptation=x", "--param k") or as the Python API's keywords
// ("variants={'adaptation': 'x'}", "params={'k': ...}").
enum class OverrideStyle { kCommandLine, kPython };

// "--variant name=choice" or "variants={'name': 'choice'}".
std::string variant_override_text(OverrideStyle style, const std::string& name,
                                  const std::string& choice);
// "--param name" or "params={'name': ...}".
std::string parameter_override_text(OverrideStyle style, const std::string& name);

struct LoadOptions {
  // Variant choices by variant name ("adaptation") or by path ("vessel1/adaptation");
  // these win over the file's defaults and the instances' bindings.
  std::map<std::string, std::string> variants;
  // Values for the top-level file's parameters.
  std::map<std::string, Json> parameters;
  // The most blocks (leaf blocks, Inports and Outports) the expanded diagram may have
  // (--max-blocks).
  std::int64_t max_blocks = kDefaultMaxBlocks;
  // How messages name `variants` and `parameters`.
  OverrideStyle style = OverrideStyle::kCommandLine;
  // Files read, parsed and checked by earlier loads, shared with this one (a sweep's
  // cases read each file once); nullptr: this load's own (framework/io/file_cache.hpp).
  FileCache* files = nullptr;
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
  std::vector<std::string> plugins;                      // the plugin files its files load
  std::vector<ConditionResult> conditions;  // every file's, per instance, in load order
};

// Checks a loaded diagram's log against its System: every reference names a signal, and
// the metrics and figures read logged columns (figures also name variants and their
// choices). Throws DiagramError located at the file's /log/<column>, /metrics or /figures.
void check_log_references(const LoadedDiagram& diagram);

}  // namespace flotilla
