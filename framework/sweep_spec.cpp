#include "framework/sweep_spec.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "framework/error.hpp"
#include "framework/format.hpp"
#include "framework/json_loader.hpp"

namespace flotilla {

namespace {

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
      if (v.contains("from") || v.contains("to"))
        fail(path, "give either \"values\" or a range (\"from\", \"to\"), not both");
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
      for (long k = 0; k < n; ++k) {
        const double s = n == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(n - 1);
        // The ends exactly as written; in between, linear or geometric steps.
        // Log: the exponent as a weighted mean of the ends' decimal exponents, so that a
        // range of decades gives exact powers of ten (1e2, 1e3, 1e4, 1e5).
        const double e = (std::log10(from) * static_cast<double>(n - 1 - k) +
                          std::log10(to) * static_cast<double>(k)) /
                         static_cast<double>(n - 1);
        const double x = k == 0       ? from
                         : k == n - 1 ? to
                         : log        ? std::pow(10.0, e)
                                      : from + s * (to - from);
        out.emplace_back(x);
      }
      return out;
    }
    if (log) fail(path + "/step", "a log range takes \"count\", not \"step\"");
    const double step = number(v["step"], path + "/step");
    if (!(step > 0.0) || (to - from) / step > static_cast<double>(kMaxSweepCases))
      fail(path + "/step",
           "expected a step > 0 giving at most " + std::to_string(kMaxSweepCases) + " values");
    const auto n = static_cast<long>(std::floor((to - from) / step * (1.0 + 1e-12))) + 1;
    if (n < 1) fail(path, "the range is empty (to < from)");
    for (long k = 0; k < n; ++k) out.emplace_back(from + static_cast<double>(k) * step);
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

    if (root.contains("variants")) {
      const Json& v = root["variants"];
      if (!v.is_object()) fail("/variants", "expected an object {variant: [choices]}");
      for (const auto& [name, choices] : v.items()) {
        const std::string path = "/variants/" + name;
        if (!choices.is_array() || choices.empty())
          fail(path, "expected a non-empty array of choices");
        std::vector<std::string> list;
        for (std::size_t i = 0; i < choices.size(); ++i)
          list.push_back(string(choices[i], path + "/" + std::to_string(i)));
        spec.variants.emplace_back(name, std::move(list));
      }
    }
    if (root.contains("parameters")) {
      const Json& p = root["parameters"];
      if (!p.is_object()) fail("/parameters", "expected an object {parameter: values}");
      for (const auto& [name, v] : p.items())
        spec.parameters.push_back({name, values(v, "/parameters/" + name)});
    }
    if (root.contains("seeds")) {
      const Json& s = root["seeds"];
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
          fail("/parameters/" + a.name,
               "'" + a.name + "' is the seed parameter, swept by \"seeds\"");
    }
    if (root.contains("metrics")) {
      const Json& m = root["metrics"];
      if (!m.is_array()) fail("/metrics", "expected an array of the diagram's metric names");
      for (std::size_t i = 0; i < m.size(); ++i)
        spec.metrics.push_back(string(m[i], "/metrics/" + std::to_string(i)));
    }
    if (root.contains("solver")) {
      const Json& s = root["solver"];
      check_keys(s, "/solver",
                 {"method", "linear_solver", "rtol", "atol", "t_final", "output_interval",
                  "max_step", "comment"},
                 "an object of solver settings");
      auto num = [&](const char* key, std::optional<double>& into) {
        if (s.contains(key)) into = number(s[key], std::string("/solver/") + key);
      };
      if (s.contains("method")) spec.solver.method = string(s["method"], "/solver/method");
      if (s.contains("linear_solver"))
        spec.solver.linear_solver = string(s["linear_solver"], "/solver/linear_solver");
      num("rtol", spec.solver.rtol);
      num("atol", spec.solver.atol);
      num("t_final", spec.solver.t_final);
      num("output_interval", spec.solver.output_interval);
      num("max_step", spec.solver.max_step);
    }
    long cases = std::max(1, spec.seed_count);
    for (const auto& [name, choices] : spec.variants) cases *= static_cast<long>(choices.size());
    for (const SweepAxis& a : spec.parameters) {
      cases *= static_cast<long>(a.values.size());
      if (cases > kMaxSweepCases) break;
    }
    if (cases > kMaxSweepCases)
      fail("", "the sweep has more than " + std::to_string(kMaxSweepCases) + " cases");
    return spec;
  }

 private:
  std::string file_;
};

std::string value_text(const Json& v) {
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  const Json root = read_json_file(path);
  return SweepParser(path).parse(root);
}

std::string SweepCase::group_key() const {
  std::string key;
  for (const auto& [name, choice] : variants) key += (key.empty() ? "" : " ") + name + "=" + choice;
  for (const auto& [name, value] : parameters)
    key += (key.empty() ? "" : " ") + name + "=" + value_text(value);
  return key;
}

std::vector<SweepCase> expand_cases(const SweepSpec& spec) {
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
