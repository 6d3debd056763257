#include "framework/studies/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"
#include "framework/io/json_loader.hpp"

namespace flotilla {

namespace {

constexpr double kExactIntegers = 9007199254740992.0;  // 2^53

// The decimal places p (0 to 15) of v when v is a decimal: the double nearest to an
// integer over 10^p (0.1 has 1, 2.5e-3 has 4, 100 has 0, 1/3 has none).
std::optional<int> decimal_places(double v) {
  double scale = 1.0;  // 10^p, exact
  for (int p = 0; p <= 15; ++p, scale *= 10.0) {
    const double m = std::round(v * scale);
    if (std::fabs(m) >= kExactIntegers) return std::nullopt;
    if (m / scale == v) return p;
  }
  return std::nullopt;
}

// The values of a linear range as exact decimals: when `from` and `to` (and `step`) are
// decimals of up to 15 places, value k is (F d + (T - F) k) / (d 10^p) (count ranges,
// d = count - 1) or (F + k S) / 10^p (step ranges), F, T, S the ends and the step in units
// of 10^-p: integers, so that each value is one correctly rounded division, the double
// nearest to the decimal (0.1 to 0.5 in 4 steps gives 0.3, not 0.30000000000000004).
// Empty when they are not such decimals.
struct DecimalGrid {
  double scale = 1.0, from = 0.0, to = 0.0, step = 0.0;
};
std::optional<DecimalGrid> decimal_grid(double from, double to, std::optional<double> step) {
  int p = 0;
  for (const double v : {from, to, step.value_or(0.0)}) {
    const std::optional<int> places = decimal_places(v);
    if (!places) return std::nullopt;
    p = std::max(p, *places);
  }
  DecimalGrid g;
  for (int i = 0; i < p; ++i) g.scale *= 10.0;
  g.from = std::round(from * g.scale);
  g.to = std::round(to * g.scale);
  g.step = step ? std::round(*step * g.scale) : 0.0;
  return g;
}

class SweepParser {
 public:
  explicit SweepParser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DiagramError(file_ + ": " + (path.empty() ? "/" : path) + ": " + what);
  }

  void check_keys(const Json& v, const std::string& path, const std::set<std::string>& allowed,
                  const std::string& expected) const {
    if (!v.is_object()) fail(path, "expected " + expected + ", got " + std::string(v.type_name()));
    for (const auto& [key, value] : v.items())
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(path + "/" + key, "unknown key '" + key + "' (allowed here: " + list + ")");
      }
  }

  double number(const Json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + std::string(v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "expected a finite number");
    return x;
  }

  std::string string(const Json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
  }

  long count(const Json& v, const std::string& path, long least) const {
    const double x = number(v, path);
    if (x != std::floor(x) || x < static_cast<double>(least) ||
        x > static_cast<double>(kMaxSweepCases))
      fail(path, "expected an integer from " + std::to_string(least) + " to " +
                     std::to_string(kMaxSweepCases) + ", got " + format_number(x));
    return static_cast<long>(x);
  }

  // A list of values, or a range {"from", "to", "count"[, "scale": "linear" | "log"]}, or
  // {"from", "to", "step"}, or {"values": [...]}.
  std::vector<Json> values(const Json& v, const std::string& path) const {
    if (v.is_array()) {
      if (v.empty()) fail(path, "expected at least one value");
      return {v.begin(), v.end()};
    }
    check_keys(v, path, {"values", "from", "to", "count", "step", "scale", "comment"},
               "a list of values or a range {\"from\", \"to\", \"count\"}");
    if (v.contains("values")) {
      for (const char* key : {"from", "to", "count", "step", "scale"})
        if (v.contains(key))
          fail(path + "/" + key,
               "give either \"values\" or a range (\"from\", \"to\", ...), not both");
      return values(v["values"], path + "/values");
    }
    if (!v.contains("from") || !v.contains("to")) fail(path, "a range needs \"from\" and \"to\"");
    const double from = number(v["from"], path + "/from");
    const double to = number(v["to"], path + "/to");
    const bool log = v.contains("scale") && string(v["scale"], path + "/scale") == "log";
    if (v.contains("scale") && !log && v["scale"] != "linear")
      fail(path + "/scale", "expected \"linear\" or \"log\"");
    if (v.contains("count") == v.contains("step"))
      fail(path, "a range needs exactly one of \"count\" and \"step\"");
    if (log && !(from > 0.0 && to > 0.0)) fail(path, "a log range needs from > 0 and to > 0");
    std::vector<Json> out;
    if (v.contains("count")) {
      const long n = count(v["count"], path + "/count", 1);
      const auto d = static_cast<double>(n - 1);
      std::optional<DecimalGrid> g = log ? std::nullopt : decimal_grid(from, to, std::nullopt);
      if (g && ((std::fabs(g->from) + std::fabs(g->to - g->from)) * d >= kExactIntegers ||
                g->scale * d >= kExactIntegers))
        g.reset();
      for (long k = 0; k < n; ++k) {
        const auto kd = static_cast<double>(k);
        // The ends exactly as written; in between, linear or geometric steps.
        double x = from;
        if (k > 0 && k == n - 1)
          x = to;
        else if (k > 0 && log)
          // The exponent as a weighted mean of the ends' decimal exponents, so that a range
          // of decades gives exact powers of ten (1e2, 1e3, 1e4, 1e5).
          x = std::pow(10.0, (std::log10(from) * (d - kd) + std::log10(to) * kd) / d);
        else if (k > 0 && g)
          x = (g->from * d + (g->to - g->from) * kd) / (g->scale * d);
        else if (k > 0)
          x = from + kd / d * (to - from);
        out.emplace_back(x);
      }
      return out;
    }
    if (log) fail(path + "/step", "a log range takes \"count\", not \"step\"");
    const double step = number(v["step"], path + "/step");
    if (!(step > 0.0) || (to - from) / step > static_cast<double>(kMaxSweepCases))
      fail(path + "/step",
           "expected a step > 0 giving at most " + std::to_string(kMaxSweepCases) + " values");
    std::optional<DecimalGrid> g = decimal_grid(from, to, step);
    // With decimals, the count is exact: 0 to 0.3 by 0.1 has 4 values.
    const auto n = static_cast<long>(g ? std::floor((g->to - g->from) / g->step)
                                       : std::floor((to - from) / step * (1.0 + 1e-12))) +
                   1;
    if (n < 1) fail(path, "the range is empty (to < from)");
    if (g && std::fabs(g->from) + std::fabs(g->step) * static_cast<double>(n) >= kExactIntegers)
      g.reset();
    for (long k = 0; k < n; ++k) {
      const auto kd = static_cast<double>(k);
      out.emplace_back(g ? (g->from + kd * g->step) / g->scale : from + kd * step);
    }
    return out;
  }

  SweepSpec parse(const Json& root) {
    check_keys(root, "",
               {"$schema", "name", "description", "diagram", "variants", "parameters", "seeds",
                "solver", "metrics", "comment"},
               "a sweep object with \"diagram\"");
    SweepSpec spec;
    spec.file = file_;
    if (!root.contains("diagram")) fail("", "a sweep needs \"diagram\" (the diagram file's path)");
    const std::filesystem::path diagram(string(root["diagram"], "/diagram"));
    spec.diagram =
        diagram.is_absolute()
            ? diagram.string()
            : (std::filesystem::path(file_).parent_path() / diagram).lexically_normal().string();
    if (root.contains("description"))
      spec.description = string(root["description"], "/description");

    if (root.contains("variants")) spec.variants = parse_variants(root["variants"]);
    if (root.contains("parameters")) {
      const Json& p = root["parameters"];
      if (!p.is_object()) fail("/parameters", "expected an object {parameter: values}");
      for (const auto& [name, v] : p.items())
        spec.parameters.push_back({name, values(v, "/parameters/" + name)});
    }
    if (root.contains("seeds")) parse_seeds(root["seeds"], spec);
    if (root.contains("metrics")) {
      const Json& m = root["metrics"];
      if (!m.is_array()) fail("/metrics", "expected an array of the diagram's metric names");
      for (std::size_t i = 0; i < m.size(); ++i)
        spec.metrics.push_back(string(m[i], "/metrics/" + std::to_string(i)));
    }
    if (root.contains("solver")) spec.solver = parse_solver(root["solver"]);
    check_case_count(spec);
    return spec;
  }

  // "variants": {variant: [choices]}.
  std::vector<std::pair<std::string, std::vector<std::string>>> parse_variants(const Json& v) {
    std::vector<std::pair<std::string, std::vector<std::string>>> variants;
    if (!v.is_object()) fail("/variants", "expected an object {variant: [choices]}");
    for (const auto& [name, choices] : v.items()) {
      const std::string path = "/variants/" + name;
      if (!choices.is_array() || choices.empty())
        fail(path, "expected a non-empty array of choices");
      std::vector<std::string> list;
      for (std::size_t i = 0; i < choices.size(); ++i)
        list.push_back(string(choices[i], path + "/" + std::to_string(i)));
      variants.emplace_back(name, std::move(list));
    }
    return variants;
  }

  // "seeds": {"count", "first", "parameter"}; the seed parameter is not swept otherwise.
  void parse_seeds(const Json& s, SweepSpec& spec) {
    check_keys(s, "/seeds", {"parameter", "count", "first", "comment"},
               "{\"count\": n, \"first\": 1, \"parameter\": \"seed\"}");
    if (!s.contains("count")) fail("/seeds", "needs \"count\"");
    spec.seed_count = static_cast<int>(count(s["count"], "/seeds/count", 1));
    if (s.contains("first")) {
      const double first = number(s["first"], "/seeds/first");
      if (first != std::floor(first) || first < 0 || first > 4.5e15)
        fail("/seeds/first", "expected an integer >= 0");
      spec.first_seed = static_cast<std::int64_t>(first);
    }
    if (s.contains("parameter")) spec.seed_parameter = string(s["parameter"], "/seeds/parameter");
    for (const SweepAxis& a : spec.parameters)
      if (a.name == spec.seed_parameter)
        fail("/parameters/" + a.name, "'" + a.name + "' is the seed parameter, swept by \"seeds\"");
  }

  // "solver": overrides of every case's solver settings.
  SweepSolver parse_solver(const Json& s) {
    SweepSolver solver;
    check_keys(s, "/solver",
               {"method", "linear_solver", "rtol", "atol", "t_final", "output_interval", "max_step",
                "comment"},
               "an object of solver settings");
    auto num = [&](const char* key, std::optional<double>& into) {
      if (s.contains(key)) into = number(s[key], std::string("/solver/") + key);
    };
    if (s.contains("method")) solver.method = string(s["method"], "/solver/method");
    if (s.contains("linear_solver"))
      solver.linear_solver = string(s["linear_solver"], "/solver/linear_solver");
    num("rtol", solver.rtol);
    num("atol", solver.atol);
    num("t_final", solver.t_final);
    num("output_interval", solver.output_interval);
    num("max_step", solver.max_step);
    return solver;
  }

  // Refuses more than kMaxSweepCases cases (counted without overflow).
  void check_case_count(const SweepSpec& spec) {
    long cases = std::max(1, spec.seed_count);
    for (const auto& [name, choices] : spec.variants) cases *= static_cast<long>(choices.size());
    for (const SweepAxis& a : spec.parameters) {
      cases *= static_cast<long>(a.values.size());
      if (cases > kMaxSweepCases) break;
    }
    if (cases > kMaxSweepCases)
      fail("", "the sweep has more than " + std::to_string(kMaxSweepCases) + " cases");
  }

 private:
  std::string file_;
};

}  // namespace

std::string sweep_value_text(const Json& v) {
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

SweepSpec load_sweep(const std::string& path) {
  const Json root = read_json_file(path, "sweep file");
  return SweepParser(path).parse(root);
}

SweepSpec load_sweep_text(const std::string& text, const std::string& path) {
  const Json root = parse_json_text(text, path);
  return SweepParser(path).parse(root);
}

std::string SweepCase::group_key() const {
  std::string key;
  for (const auto& [name, choice] : variants) key += (key.empty() ? "" : " ") + name + "=" + choice;
  for (const auto& [name, value] : parameters)
    key += (key.empty() ? "" : " ") + name + "=" + sweep_value_text(value);
  return key;
}

std::vector<SweepCase> expand_cases(const SweepSpec& spec) {
  // load_sweep checked these, but the command line's --seeds may have changed the seeds.
  if (spec.seed_count > 0)
    for (const SweepAxis& a : spec.parameters)
      if (a.name == spec.seed_parameter)
        throw DiagramError(spec.file + ": /parameters/" + a.name + ": '" + a.name +
                           "' is the seed parameter, swept by the seeds (\"seeds\" or --seeds)");
  long total = std::max(1, spec.seed_count);
  for (const auto& [name, choices] : spec.variants)
    if (total <= kMaxSweepCases) total *= static_cast<long>(choices.size());
  for (const SweepAxis& a : spec.parameters)
    if (total <= kMaxSweepCases) total *= static_cast<long>(a.values.size());
  if (total > kMaxSweepCases)
    throw DiagramError(spec.file + ": /: the sweep has more than " +
                       std::to_string(kMaxSweepCases) + " cases");
  std::vector<SweepCase> cases(1);
  for (const auto& [name, choices] : spec.variants) {
    std::vector<SweepCase> next;
    for (const SweepCase& c : cases)
      for (const std::string& choice : choices) {
        SweepCase d = c;
        d.variants.emplace_back(name, choice);
        next.push_back(std::move(d));
      }
    cases = std::move(next);
  }
  for (const SweepAxis& axis : spec.parameters) {
    std::vector<SweepCase> next;
    for (const SweepCase& c : cases)
      for (const Json& value : axis.values) {
        SweepCase d = c;
        d.parameters.emplace_back(axis.name, value);
        next.push_back(std::move(d));
      }
    cases = std::move(next);
  }
  if (spec.seed_count > 0) {
    std::vector<SweepCase> next;
    for (const SweepCase& c : cases)
      for (int k = 0; k < spec.seed_count; ++k) {
        SweepCase d = c;
        d.seed = spec.first_seed + k;
        next.push_back(std::move(d));
      }
    cases = std::move(next);
  }
  for (std::size_t i = 0; i < cases.size(); ++i) cases[i].index = static_cast<int>(i);
  return cases;
}

}  // namespace flotilla
