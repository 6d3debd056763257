#include "framework/studies/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/io/run_output.hpp"

namespace flotilla {

namespace fs = std::filesystem;

namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The metric columns in order of first appearance over the cases (in case order).
std::vector<std::string> metric_columns(const std::vector<CaseResult>& results) {
  std::vector<std::string> columns;
  for (const CaseResult& r : results)
    for (const auto& [name, value] : r.metrics)
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
  return columns;
}

double find_metric(const CaseResult& r, const std::string& name) {
  for (const auto& [n, v] : r.metrics)
    if (n == name) return v;
  return std::nan("");
}

}  // namespace

std::string cases_csv(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                      const std::vector<CaseResult>& results) {
  const std::vector<std::string> metrics = metric_columns(results);
  std::ostringstream out;
  out << "case,status";
  for (const auto& [name, choices] : spec.variants) out << "," << csv_field(name);
  for (const SweepAxis& a : spec.parameters) out << "," << csv_field(a.name);
  if (spec.seed_count > 0) out << "," << csv_field(spec.seed_parameter);
  for (const std::string& m : metrics) out << "," << csv_field(m);
  out << ",message\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SweepCase& c = cases[i];
    const CaseResult& r = results[i];
    out << c.index << "," << (r.completed ? "completed" : "failed");
    for (const auto& [name, choice] : c.variants) out << "," << csv_field(choice);
    for (const auto& [name, value] : c.parameters) out << "," << csv_field(sweep_value_text(value));
    if (c.seed) out << "," << *c.seed;
    for (const std::string& m : metrics) {
      const double v = find_metric(r, m);
      out << ",";
      if (r.completed && !std::isnan(v)) out << format_number(v);
    }
    out << "," << csv_field(r.message) << "\n";
  }
  return out.str();
}

Json sweep_summary(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                   const std::vector<CaseResult>& results) {
  const std::vector<std::string> metrics = metric_columns(results);
  // Groups in order of their first case.
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string key = cases[i].group_key();
    if (!members.count(key)) order.push_back(key);
    members[key].push_back(i);
  }
  Json groups = Json::array();
  for (const std::string& key : order) {
    const auto& idx = members[key];
    const SweepCase& first = cases[idx.front()];
    Json settings = Json::object();
    for (const auto& [name, choice] : first.variants) settings[name] = choice;
    for (const auto& [name, value] : first.parameters) settings[name] = value;
    long completed = 0;
    for (std::size_t i : idx) completed += results[i].completed ? 1 : 0;
    Json stats = Json::object();
    for (const std::string& m : metrics) {
      std::vector<double> v;
      for (std::size_t i : idx)
        if (results[i].completed && !std::isnan(find_metric(results[i], m)))
          v.push_back(find_metric(results[i], m));
      if (v.empty()) continue;
      double sum = 0.0;
      for (double x : v) sum += x;
      const double mean = sum / static_cast<double>(v.size());
      double squares = 0.0;
      for (double x : v) squares += (x - mean) * (x - mean);
      // The sample standard deviation (n - 1); 0 for a single case.
      const double sd = v.size() > 1 ? std::sqrt(squares / static_cast<double>(v.size() - 1)) : 0.0;
      stats[m] = {{"n", v.size()},
                  {"mean", mean},
                  {"std", sd},
                  {"min", *std::min_element(v.begin(), v.end())},
                  {"max", *std::max_element(v.begin(), v.end())}};
    }
    groups.push_back({{"group", key},
                      {"settings", settings},
                      {"cases", idx.size()},
                      {"completed", completed},
                      {"failed", static_cast<long>(idx.size()) - completed},
                      {"metrics", stats}});
  }
  return {{"sweep", spec.file},
          {"diagram", spec.diagram},
          {"description", spec.description},
          {"seeds", spec.seed_count},
          {"groups", groups}};
}

std::string summary_markdown(const SweepSpec& spec, const Json& summary) {
  std::ostringstream out;
  out << "# Sweep " << spec.file << "\n\n";
  if (!spec.description.empty()) out << spec.description << "\n\n";
  out << "Diagram `" << spec.diagram << "`";
  if (spec.seed_count > 0)
    out << "; " << spec.seed_count << " seeds (`" << spec.seed_parameter
        << "` = " << spec.first_seed << " ... " << spec.first_seed + spec.seed_count - 1
        << ") per group";
  out << ". Statistics over the completed cases of each group (std: sample standard "
         "deviation).\n\n";
  out << "| group | cases | failed |\n|---|---:|---:|\n";
  for (const Json& g : summary["groups"])
    out << "| " << (g["group"].get<std::string>().empty() ? "(all)" : g["group"].get<std::string>())
        << " | " << g["cases"] << " | " << g["failed"] << " |\n";
  // One table per metric column, a row per group.
  std::vector<std::string> columns;
  for (const Json& g : summary["groups"])
    for (const auto& [name, v] : g["metrics"].items())
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
  auto number = [](const Json& v) {
    std::ostringstream s;
    s.precision(4);
    s << v.get<double>();
    return s.str();
  };
  for (const std::string& c : columns) {
    out << "\n### " << c
        << "\n\n| group | n | mean | std | min | max |\n|---|---:|---:|---:|---:|---:|\n";
    for (const Json& g : summary["groups"]) {
      if (!g["metrics"].contains(c)) continue;
      const Json& s = g["metrics"][c];
      out << "| "
          << (g["group"].get<std::string>().empty() ? "(all)" : g["group"].get<std::string>())
          << " | " << s["n"] << " | " << number(s["mean"]) << " | " << number(s["std"]) << " | "
          << number(s["min"]) << " | " << number(s["max"]) << " |\n";
    }
  }
  return out.str();
}

void write_sweep_outputs(const std::string& directory, const SweepSpec& spec,
                         const std::vector<SweepCase>& cases,
                         const std::vector<CaseResult>& results, const SweepRunInfo& info) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw Error("cannot create output directory '" + directory + "': " + ec.message());
  const fs::path dir(directory);
  write_file_atomically((dir / "cases.csv").string(), cases_csv(spec, cases, results));
  const Json summary = sweep_summary(spec, cases, results);
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomically((dir / "summary.md").string(), summary_markdown(spec, summary));
  long failed = 0, steps = 0;
  double case_seconds = 0.0;
  for (const CaseResult& r : results) {
    failed += r.completed ? 0 : 1;
    steps += r.steps;
    case_seconds += r.wall_seconds;
  }
  const Json run = {{"sweep", spec.file},           {"diagram", spec.diagram},
                    {"cases", cases.size()},        {"failed", failed},
                    {"ranks", info.ranks},          {"wall_seconds", info.wall_seconds},
                    {"case_seconds", case_seconds}, {"steps", steps}};
  write_file_atomically((dir / "sweep.json").string(), run.dump(2) + "\n");
  for (const char* stale : {"cases.csv.partial", "sweep.json.partial"}) fs::remove(dir / stale, ec);
}

void write_interrupted_sweep_outputs(const std::string& directory, const SweepSpec& spec,
                                     const std::vector<SweepCase>& cases,
                                     const std::vector<CaseResult>& results,
                                     const SweepRunInfo& info) {
  std::vector<SweepCase> done;
  for (const CaseResult& r : results) done.push_back(cases.at(static_cast<std::size_t>(r.index)));
  const fs::path dir(directory);
  write_file((dir / "cases.csv.partial").string(), cases_csv(spec, done, results));
  const Json run = {{"sweep", spec.file},
                    {"diagram", spec.diagram},
                    {"status", "interrupted"},
                    {"cases", cases.size()},
                    {"cases_done", done.size()},
                    {"ranks", info.ranks},
                    {"wall_seconds", info.wall_seconds}};
  write_file((dir / "sweep.json.partial").string(), run.dump(2) + "\n");
}

}  // namespace flotilla
