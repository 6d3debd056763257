#include "framework/studies/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "framework/engine/csv_table.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/signal_sink.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/studies/metrics.hpp"
#include "framework/studies/run_directory.hpp"

namespace flotilla {

namespace {

std::string variant_key(const SweepCase& c) {
  std::string key;
  for (const auto& [name, choice] : c.variants) key += name + "=" + choice + ";";
  return key;
}

// The first case (in case order) of c's variant choices: every parameter at its first value,
// the first seed. Its build serves all the cases of those choices, on every MPI rank alike,
// whichever of them the rank runs.
SweepCase first_case_of(const SweepSpec& spec, const SweepCase& c) {
  SweepCase first;
  first.variants = c.variants;
  for (const SweepAxis& a : spec.parameters) first.parameters.emplace_back(a.name, a.values.at(0));
  if (spec.seed_count > 0) first.seed = spec.first_seed;
  return first;
}

// One metric's result as columns: a number; a list (by label when the metric has one
// label per entry, else by index); nested lists by index.
void flatten(const std::string& name, const Json& value, const std::vector<std::string>& labels,
             std::vector<std::pair<std::string, double>>& out) {
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string key = labels.size() == value.size() ? labels[i] : std::to_string(i);
      flatten(name + "[" + key + "]", value[i], {}, out);
    }
    return;
  }
  out.emplace_back(
      name, value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN());
}

// The sweep's solver settings over a case's diagram's: the file's "solver", then the
// command line's. A value that fails is blamed on the option that set it (--t-final), else
// on the sweep file's /solver/<key>, else on the diagram's own /solver/<key>.
void apply(const SweepSpec& spec, SolverSettings& settings) {
  try {
    spec.solver.apply_to(settings);  // an unknown method or linear solver
  } catch (const DiagramError& e) {
    throw DiagramError(SourceLocation{spec.file, "/solver"}, e.message());
  }
  spec.command_line.apply_to(settings);
  try {
    validate(settings);
  } catch (const SolverSettingError& e) {
    const std::string& key = e.key();
    if (!spec.command_line.blamed(key).empty())
      throw DiagramError(command_line_option(key) + " " + spec.command_line.value_text(key) + ": " +
                         e.message());
    if (!spec.solver.blamed(key).empty())
      throw DiagramError(SourceLocation{spec.file, "/solver/" + key}, e.message());
    throw DiagramError(SourceLocation{spec.diagram, "/solver/" + key},
                       e.message() + " (with the solver settings of the sweep " + spec.file + ")");
  }
}

// An error of the sweep's diagram, as the sweep reports it: "sweep.json: the diagram
// d.json: /solver/t_final: ...", the diagram's path said once.
DiagramError in_diagram(const SweepSpec& spec, const Error& e) {
  const std::string text = e.what();
  const std::string prefix = message_text(spec.diagram) + ": ";
  const bool named = text.compare(0, prefix.size(), prefix) == 0;
  return DiagramError(spec.file + ": the diagram " + (named ? "" : spec.diagram + ": ") + text);
}

}  // namespace

Json to_json(const CaseResult& r) {
  Json metrics = Json::array();
  for (const auto& [name, value] : r.metrics)
    metrics.push_back({name, std::isfinite(value) ? Json(value) : Json()});
  return {{"index", r.index},  {"completed", r.completed},       {"message", r.message},
          {"steps", r.steps},  {"wall_seconds", r.wall_seconds}, {"run_seconds", r.run_seconds},
          {"metrics", metrics}};
}

CaseResult case_result_from_json(const Json& j) {
  CaseResult r;
  r.index = j.at("index").get<int>();
  r.completed = j.at("completed").get<bool>();
  r.message = j.at("message").get<std::string>();
  r.steps = j.at("steps").get<long>();
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.run_seconds = j.at("run_seconds").get<double>();
  for (const Json& m : j.at("metrics"))
    r.metrics.emplace_back(m[0].get<std::string>(), m[1].is_number()
                                                        ? m[1].get<double>()
                                                        : std::numeric_limits<double>::quiet_NaN());
  return r;
}

SweepRunner::SweepRunner(const SweepSpec& spec, const SweepCase& first_case,
                         const RunLimits& limits, std::int64_t max_blocks)
    : spec_(spec), limits_(limits), max_blocks_(max_blocks) {
  // The diagram with the first case's variants and its own parameter values: what is
  // wrong here is wrong for every case (a case's own values may fail on their own).
  LoadOptions defaults;
  defaults.max_blocks = max_blocks_;
  defaults.files = &files_;
  for (const auto& [name, choice] : first_case.variants) defaults.variants[name] = choice;
  LoadedDiagram d;
  try {
    d = load_diagram(spec.diagram, defaults);
  } catch (const DiagramError& e) {
    throw in_diagram(spec, e);
  }
  auto require_parameter = [&](const std::string& name, const std::string& path) {
    if (d.parameters.contains(name)) return;
    std::string known;
    for (const auto& [k, v] : d.parameters.items()) known += (known.empty() ? "" : ", ") + k;
    throw DiagramError(spec.file + ": " + path + ": '" + name + "' is not a parameter of " +
                       spec.diagram + " (its parameters: " + known + ")");
  };
  for (const SweepAxis& a : spec.parameters) require_parameter(a.name, "/parameters/" + a.name);
  if (spec.seed_count > 0) require_parameter(spec.seed_parameter, "/seeds/parameter");
  for (const std::string& name : spec.metrics) {
    bool found = false;
    std::string known;
    for (const MetricSpec& m : d.metrics) {
      found = found || m.name == name;
      known += (known.empty() ? "" : ", ") + m.name;
    }
    if (!found)
      throw DiagramError(spec.file + ": /metrics: '" + name + "' is not a metric of " +
                         spec.diagram + " (its metrics: " + (known.empty() ? "none" : known) + ")");
  }
  SolverSettings settings = d.solver;
  apply(spec, settings);
  try {
    check_run_limits(d, settings, limits_,
                     [this](const std::string& k) { return sweep_setting(k); });
  } catch (const DiagramError& e) {
    throw in_diagram(spec, e);
  }
  // Every choice of the sweep's variants exists (a typo is the sweep's error, not a failed
  // case per choice). Variants inactive with the first case's choices are checked as their
  // cases load.
  for (const auto& [name, choices] : spec.variants)
    for (const VariantInfo& v : d.variants) {
      if (v.name != name && v.path != name) continue;
      for (std::size_t i = 0; i < choices.size(); ++i)
        if (std::find(v.choices.begin(), v.choices.end(), choices[i]) == v.choices.end()) {
          std::string known;
          for (const std::string& k : v.choices) known += (known.empty() ? "" : ", ") + k;
          throw DiagramError(spec.file + ": /variants/" + name + "/" + std::to_string(i) + ": '" +
                             choices[i] + "' is not a choice of variant '" + v.path + "' of " +
                             spec.diagram + " (its choices: " + known + ")");
        }
    }
  // This build (the diagram's own parameter values) only checks the sweep: the first case
  // of each choice of variants builds the diagram that serves that choice's cases
  // (built_for), so values that all differ from the defaults in structure (a single sample
  // time) still run.
}

std::string SweepRunner::sweep_setting(const std::string& key) const {
  if (!spec_.command_line.blamed(key).empty())
    return command_line_option(key) + " " + spec_.command_line.value_text(key);
  return "the sweep's " + key + " (" + spec_.file + ": /solver/" + key + ")";
}

LoadOptions SweepRunner::options_for(const SweepCase& c) {
  LoadOptions o;
  o.max_blocks = max_blocks_;
  o.files = &files_;
  for (const auto& [name, choice] : c.variants) o.variants[name] = choice;
  for (const auto& [name, value] : c.parameters) o.parameters[name] = value;
  if (c.seed) o.parameters[spec_.seed_parameter] = Json(*c.seed);
  return o;
}

SweepRunner::KeptBuild& SweepRunner::built_for(const SweepCase& c, LoadedDiagram&& fresh) {
  const std::string key = variant_key(c);
  auto it = built_.find(key);
  if (it == built_.end()) {
    const SweepCase first = first_case_of(spec_, c);
    if (first.parameters == c.parameters && first.seed == c.seed)
      return built_.emplace(key, KeptBuild{std::move(fresh), nullptr}).first->second;
    // Another rank may run the first case; build it here too. If its values do not load,
    // the diagram's own values with these variant choices serve instead.
    LoadedDiagram reference;
    try {
      reference = load_diagram(spec_.diagram, options_for(first));
    } catch (const DiagramError&) {
      LoadOptions defaults;
      defaults.max_blocks = max_blocks_;
      defaults.files = &files_;
      for (const auto& [name, choice] : c.variants) defaults.variants[name] = choice;
      reference = load_diagram(spec_.diagram, defaults);
    }
    it = built_.emplace(key, KeptBuild{std::move(reference), nullptr}).first;
  }
  LoadedDiagram& kept = it->second.diagram;
  kept.system.take_blocks_from(std::move(fresh.system));
  // What else may depend on parameters: the solver (t_final = "=20*T"), the metrics'
  // windows ("last": "=T_avg") and the log's references.
  kept.solver = fresh.solver;
  kept.metrics = std::move(fresh.metrics);
  kept.log = std::move(fresh.log);
  return it->second;
}

CaseResult SweepRunner::run(const SweepCase& c, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult result;
  result.index = c.index;
  try {
    KeptBuild& build = built_for(c, load_diagram(spec_.diagram, options_for(c)));
    const LoadedDiagram& d = build.diagram;
    SolverSettings settings = d.solver;
    apply(spec_, settings);
    check_run_limits(d, settings, limits_,
                     [this](const std::string& k) { return sweep_setting(k); });
    if (build.simulator == nullptr)
      build.simulator = std::make_unique<Simulator>(d.system, std::move(settings));
    else
      build.simulator->rebind(std::move(settings));
    MemorySink sink;
    const RunResult run = build.simulator->run(resolve_log(d.system, d.log), sink, options);
    result.steps = run.stats.steps;
    result.run_seconds = run.stats.wall_seconds;
    result.interrupted = run.status == RunResult::Status::kInterrupted;
    if (!ran_to_end(run.status)) {
      result.message = run.message;
    } else {
      std::vector<MetricSpec> wanted;
      for (const MetricSpec& m : d.metrics)
        if (spec_.metrics.empty() ||
            std::find(spec_.metrics.begin(), spec_.metrics.end(), m.name) != spec_.metrics.end())
          wanted.push_back(m);
      const Json values = compute_metrics(wanted, table_of(sink));
      for (const MetricSpec& m : wanted)
        flatten(m.name, values.at(m.name), m.labels, result.metrics);
      result.completed = true;
    }
  } catch (const Error& e) {
    result.completed = false;
    result.message = e.what();
  } catch (const std::exception& e) {  // not expected; still the case's failure, not the sweep's
    result.completed = false;
    result.metrics.clear();
    result.message = e.what();
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace flotilla
