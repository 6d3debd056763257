// Reads a folder written by `flotilla run`, `compare` or `sweep` into the report's model,
// and writes DIR/report.html.
#include <algorithm>
#include <filesystem>
#include <vector>

#include "framework/engine/user_files.hpp"
#include "framework/engine/version.hpp"
#include "framework/io/run_output.hpp"
#include "framework/studies/report.hpp"

namespace flotilla {
namespace {

namespace fs = std::filesystem;

bool present(const fs::path& path) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

// The complete file, or what a failed run kept (".partial") when there is no complete one
// or the partial one is newer (the last run failed); "" if neither. Whatever the path is
// (a folder, a FIFO), reading it says so.
std::string existing(const fs::path& dir, const std::string& name) {
  const fs::path complete = dir / name;
  const fs::path partial = dir / (name + ".partial");
  if (!present(partial)) return present(complete) ? complete.string() : "";
  if (!present(complete)) return partial.string();
  std::error_code ec1, ec2;
  const auto complete_time = fs::last_write_time(complete, ec1);
  const auto partial_time = fs::last_write_time(partial, ec2);
  return !ec1 && !ec2 && partial_time > complete_time ? partial.string() : complete.string();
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
    const bool partial = run_file.ends_with(".partial");
    // A failed run's files with the previous complete run's beside them.
    const bool superseded = partial && present(dir / "run.json");
    const std::string metrics = existing(dir, "metrics.json");
    const std::string events = existing(dir, "events.csv");  // zero crossings, if any
    return {{"name", name},
            {"run", json(run_file)},
            {"partial", partial},
            {"superseded", superseded},
            {"metrics", metrics.empty() ? Json(nullptr) : json(metrics)},
            {"csv", log(signals)},
            {"events", events.empty() ? Json(nullptr) : Json(log(events))}};
  }

 private:
  std::string folder_;
  std::uintmax_t max_bytes_;
  std::uintmax_t data_bytes_ = 0;
};

// What a run's diagram was loaded with, as run.json records: its variant choices by path
// and its top-level parameters' values (--param included).
LoadOptions options_of_run(const Json& run, const std::string& file) {
  LoadOptions options;
  for (const char* key : {"variants", "parameters"})
    if (run.contains(key) && !run[key].is_object())
      throw DiagramError(SourceLocation{file, std::string("/") + key}, "expected an object");
  if (run.contains("variants"))
    for (const auto& [path, choice] : run["variants"].items())
      if (choice.is_string()) options.variants[path] = choice.get<std::string>();
  if (run.contains("parameters"))
    for (const auto& [name, value] : run["parameters"].items()) options.parameters[name] = value;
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
// differs between the runs (their variants checked by options_of_run).
std::string compared_variant(const Json& runs) {
  const auto variants = [](const Json& r) {
    return r.at("run").contains("variants") ? r.at("run").at("variants") : Json::object();
  };
  if (runs.size() < 2) return "";
  const Json first = variants(runs[0]);
  for (const auto& [path, choice] : first.items())
    for (const auto& r : runs)
      if (variants(r).value(path, Json()) != choice) return path.substr(path.rfind('/') + 1);
  return "";
}

// A comparison's choices: comparison.json's, in its order (the command's), then any other
// subfolder holding a run (a choice without metrics, or one that failed), by name.
std::vector<std::string> compared_choices(const fs::path& dir, const Json& comparison,
                                          const std::string& file) {
  std::vector<std::string> choices;
  for (const auto& [choice, metrics] : comparison.items()) {
    if (!is_path_name(choice))
      throw DiagramError(SourceLocation{file, ""},
                         "the choice " + quoted_for_message(choice) + " is not a folder name");
    choices.push_back(choice);
  }
  std::vector<std::string> others;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!is_path_name(name) || !entry.is_directory(ec)) continue;
    if (std::find(choices.begin(), choices.end(), name) != choices.end()) continue;
    if (!existing(entry.path(), "run.json").empty()) others.push_back(name);
  }
  std::sort(others.begin(), others.end());
  choices.insert(choices.end(), others.begin(), others.end());
  if (choices.empty())
    throw DiagramError(SourceLocation{file, ""},
                       "no choice's run: expected the choices' metrics, or folders <choice>/ "
                       "with a run.json");
  return choices;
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
    std::vector<LoadOptions> loads;
    for (const std::string& choice : compared_choices(dir, model["comparison"], comparison)) {
      runs.push_back(reader.run(dir / choice, choice));
      loads.push_back(options_of_run(runs.back()["run"], existing(dir / choice, "run.json")));
    }
    model["variant"] = compared_variant(runs);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Json& r = runs[i];
      const std::string file = existing(dir / r["name"].get<std::string>(), "run.json");
      Json d =
          diagram_part(diagram_of(r["run"], file, options), loads[i], file, options, directory);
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
                                    options_of_run(runs[0]["run"], file), file, options,
                                    directory));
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
