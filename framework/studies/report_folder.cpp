// Reads a folder written by `flotilla run`, `compare` or `sweep` into the report's model,
// and writes DIR/report.html.
#include <filesystem>
#include <set>

#include "framework/engine/user_files.hpp"
#include "framework/engine/version.hpp"
#include "framework/io/run_output.hpp"
#include "framework/studies/report.hpp"

namespace flotilla {
namespace {

namespace fs = std::filesystem;

// The complete file if there is one, else what a failed run kept (".partial"), else "".
// Whatever the path is (a folder, a FIFO), reading it says so.
std::string existing(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  for (const std::string& candidate : {name, name + ".partial"})
    if (fs::exists(fs::symlink_status(dir / candidate, ec))) return (dir / candidate).string();
  return "";
}

class FolderReader {
 public:
  FolderReader(std::string folder, std::uintmax_t max_bytes)
      : folder_(std::move(folder)), max_bytes_(max_bytes) {}

  Json json(const std::string& path) {
    const Json value = parse_json_text(read_regular_file(path, "report input"), path);
    if (!value.is_object())
      throw DiagramError(SourceLocation{path, ""}, "expected a JSON object, as flotilla writes");
    return value;
  }

  // A log's text, counted against the limit (kMaxReportDataBytes).
  std::string log(const std::string& path) {
    std::string text = read_regular_file(path, "log");
    data_bytes_ += text.size();
    if (data_bytes_ > max_bytes_)
      throw DiagramError("report: " + folder_ + ": the logs come to more than " +
                         std::to_string(max_bytes_) +
                         " bytes, more than a report inlines (log fewer signals, or a coarser "
                         "output_interval)");
    return text;
  }

  // One run's folder: run.json, signals.csv, metrics.json, events.csv (each complete, or
  // partial).
  Json run(const fs::path& dir, const std::string& name) {
    const std::string run_file = existing(dir, "run.json");
    const std::string signals = existing(dir, "signals.csv");
    if (run_file.empty() || signals.empty())
      throw DiagramError("report: " + dir.string() +
                         ": no run.json and signals.csv (not a folder that flotilla run wrote)");
    const std::string metrics = existing(dir, "metrics.json");
    const std::string events = existing(dir, "events.csv");  // zero crossings, if any
    return {{"name", name},
            {"run", json(run_file)},
            {"partial", run_file.ends_with(".partial")},
            {"metrics", metrics.empty() ? Json(nullptr) : json(metrics)},
            {"csv", log(signals)},
            {"events", events.empty() ? Json(nullptr) : Json(log(events))}};
  }

 private:
  std::string folder_;
  std::uintmax_t max_bytes_;
  std::uintmax_t data_bytes_ = 0;
};

// What a run's diagram was loaded with: its variant choices, by path, as run.json records.
LoadOptions options_of_run(const Json& run) {
  LoadOptions options;
  if (run.contains("variants") && run["variants"].is_object())
    for (const auto& [path, choice] : run["variants"].items())
      if (choice.is_string()) options.variants[path] = choice.get<std::string>();
  return options;
}

std::string diagram_of(const Json& document, const std::string& file,
                       const ReportOptions& options) {
  if (!options.diagram.empty()) return options.diagram;
  if (!document.contains("diagram") || !document["diagram"].is_string())
    throw DiagramError(SourceLocation{file, "/diagram"},
                       "expected the diagram's file name (a string)");
  return document["diagram"].get<std::string>();
}

Json diagram_part(const std::string& diagram, const LoadOptions& load, const std::string& named_by,
                  const ReportOptions& options, const std::string& scratch) {
  try {
    return report_diagram(diagram, load, options.max_drawn_blocks, scratch);
  } catch (const Error& e) {
    throw DiagramError("report: the diagram '" + diagram + "' that " + named_by +
                       " names: " + e.what() + " (give the diagram with --diagram FILE)");
  }
}

// The compared variant: the last part of the path ("vessel1/adaptation") whose choice
// differs between the runs.
std::string compared_variant(const Json& runs) {
  if (runs.size() < 2) return "";
  const Json& first = runs[0]["run"]["variants"];
  if (!first.is_object()) return "";
  for (const auto& [path, choice] : first.items())
    for (const auto& r : runs)
      if (r["run"]["variants"].value(path, Json()) != choice)
        return path.substr(path.rfind('/') + 1);
  return "";
}

}  // namespace

Json report_model(const std::string& directory, const ReportOptions& options) {
  const fs::path dir(directory);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw DiagramError("report: '" + directory + "' is not a folder (" +
                       (fs::exists(dir, ec) ? "it is a file" : "it does not exist") + ")");
  FolderReader reader(directory, options.max_data_bytes);
  Json model = {{"flotilla", kFlotillaVersion}, {"folder", directory}};
  Json runs = Json::array();
  Json diagrams = Json::array();
  if (const std::string comparison = existing(dir, "comparison.json"); !comparison.empty()) {
    model["kind"] = "compare";
    model["comparison"] = reader.json(comparison);
    for (const auto& [choice, metrics] : model["comparison"].items()) {
      if (!is_path_name(choice))
        throw DiagramError(SourceLocation{comparison, ""},
                           "the choice " + quoted_for_message(choice) + " is not a folder name");
      runs.push_back(reader.run(dir / choice, choice));
    }
    if (runs.empty())
      throw DiagramError(SourceLocation{comparison, ""}, "expected the runs' metrics by choice");
    model["variant"] = compared_variant(runs);
    for (const auto& r : runs) {
      const std::string file = (dir / r["name"].get<std::string>() / "run.json").string();
      Json d = diagram_part(diagram_of(r["run"], file, options), options_of_run(r["run"]), file,
                            options, directory);
      d["choice"] = r["name"];
      diagrams.push_back(std::move(d));
    }
  } else if (const std::string summary = existing(dir, "summary.json"); !summary.empty()) {
    model["kind"] = "sweep";
    const std::string sweep = existing(dir, "sweep.json");
    const std::string cases = existing(dir, "cases.csv");
    if (sweep.empty() || cases.empty())
      throw DiagramError("report: " + directory +
                         ": summary.json without sweep.json and cases.csv (not a folder that "
                         "flotilla sweep wrote)");
    model["sweep"] = {{"summary", reader.json(summary)},
                      {"run", reader.json(sweep)},
                      {"cases", reader.log(cases)}};
    diagrams.push_back(diagram_part(diagram_of(model["sweep"]["summary"], summary, options),
                                    LoadOptions{}, summary, options, directory));
  } else if (!existing(dir, "run.json").empty()) {
    model["kind"] = "run";
    runs.push_back(reader.run(dir, ""));
    const std::string file = existing(dir, "run.json");
    diagrams.push_back(diagram_part(diagram_of(runs[0]["run"], file, options),
                                    options_of_run(runs[0]["run"]), file, options, directory));
  } else {
    throw DiagramError("report: " + directory +
                       ": not a folder that flotilla run, compare or sweep wrote (no run.json, "
                       "comparison.json or summary.json)");
  }
  model["runs"] = std::move(runs);
  model["diagrams"] = std::move(diagrams);
  return model;
}

ReportResult write_report(const std::string& directory, const ReportOptions& options) {
  const Json model = report_model(directory, options);
  const std::string html = report_html(model);
  ReportResult result;
  result.path = (fs::path(directory) / "report.html").string();
  result.kind = model["kind"].get<std::string>();
  result.bytes = html.size();
  write_file_atomically(result.path, html);
  return result;
}

}  // namespace flotilla
