#include "framework/io/metric_spec.hpp"

#include <map>
#include <set>

#include "framework/engine/error.hpp"

namespace flotilla {

namespace {

const std::map<std::string, MetricOp>& op_names() {
  static const std::map<std::string, MetricOp> names = {
      {"final", MetricOp::kFinal},
      {"max", MetricOp::kMax},
      {"min", MetricOp::kMin},
      {"max_abs", MetricOp::kMaxAbs},
      {"mean", MetricOp::kMean},
      {"rms", MetricOp::kRms},
      {"total_variation", MetricOp::kTotalVariation},
      {"rms_error", MetricOp::kRmsError},
      {"rms_norm", MetricOp::kRmsNorm}};
  return names;
}

bool is_group(const Json& element) {
  return element.is_array();
}

void check_element(const Json& element, MetricOp op, const SourceLocation& where) {
  auto check_name = [&](const Json& n, const SourceLocation& at) {
    if (!n.is_string() || n.get<std::string>().empty())
      throw DiagramError(at, "expected a column name, got " + n.dump());
  };
  if (is_group(element)) {
    if (element.empty()) throw DiagramError(where, "expected a non-empty group of columns");
    for (std::size_t i = 0; i < element.size(); ++i)
      check_name(element[i], where / ("/" + std::to_string(i)));
    if (op == MetricOp::kRmsError && element.size() != 2)
      throw DiagramError(where,
                         "rms_error takes a group of two columns [a, b], got " + element.dump());
  } else {
    check_name(element, where);
    if (op == MetricOp::kRmsError || op == MetricOp::kRmsNorm)
      throw DiagramError(where, "this operation takes a group of columns, e.g. [\"a\", \"b\"]");
  }
}

}  // namespace

std::vector<MetricSpec> parse_metrics(const Json& section, const SourceLocation& where) {
  if (!section.is_object())
    throw DiagramError(where, "expected an object {name: {\"op\": ..., \"column\": ...}}");
  std::vector<MetricSpec> out;
  for (const auto& item : section.items()) {
    // Named variables, not a structured binding: Clang 14 cannot capture those in lambdas.
    const std::string name = item.key();
    const Json& spec = item.value();
    const SourceLocation at = where / ("/" + name);
    if (!spec.is_object()) throw DiagramError(at, "expected an object {\"op\", \"column\"}");
    for (const auto& [k, v] : spec.items())
      if (k != "op" && k != "column" && k != "columns" && k != "from" && k != "to" && k != "last" &&
          k != "labels" && k != "description")
        throw DiagramError(
            at / ("/" + k),
            "unknown key '" + k +
                "' (allowed: op, column, columns, from, to, last, labels, description)");
    MetricSpec m;
    m.name = name;
    if (!spec.contains("op") || !spec["op"].is_string())
      throw DiagramError(at / "/op",
                         "expected one of final, max, min, max_abs, mean, rms, "
                         "total_variation, rms_error, rms_norm");
    auto it = op_names().find(spec["op"].get<std::string>());
    if (it == op_names().end())
      throw DiagramError(at / "/op",
                         "unknown operation '" + spec["op"].get<std::string>() +
                             "' (expected final, max, min, max_abs, mean, rms, total_variation, "
                             "rms_error or rms_norm)");
    m.op = it->second;
    if (spec.contains("column") == spec.contains("columns"))
      throw DiagramError(at,
                         "give exactly one of \"column\" (one result) and \"columns\" (a "
                         "list of results)");
    m.list = spec.contains("columns");
    m.columns = m.list ? spec["columns"] : spec["column"];
    if (m.list) {
      if (!m.columns.is_array() || m.columns.empty())
        throw DiagramError(at / "/columns", "expected a non-empty array");
      for (std::size_t i = 0; i < m.columns.size(); ++i)
        check_element(m.columns[i], m.op, at / ("/columns/" + std::to_string(i)));
    } else {
      check_element(m.columns, m.op, at / "/column");
    }
    auto time = [&](const char* key) -> std::optional<double> {
      if (!spec.contains(key)) return std::nullopt;
      if (!spec[key].is_number())
        throw DiagramError(at / ("/" + std::string(key)), "expected a time in seconds");
      return spec[key].get<double>();
    };
    m.from = time("from");
    m.to = time("to");
    m.last = time("last");
    if (m.last && (m.from || m.to))
      throw DiagramError(at, "\"last\" and \"from\"/\"to\" exclude each other");
    if (m.last && !(*m.last >= 0.0)) throw DiagramError(at / "/last", "expected a duration >= 0");
    if (spec.contains("labels")) {
      const Json& labels = spec["labels"];
      if (!labels.is_array() || !m.list || labels.size() != m.columns.size())
        throw DiagramError(at / "/labels", "expected one label per entry of \"columns\"");
      for (const auto& l : labels) {
        if (!l.is_string()) throw DiagramError(at / "/labels", "expected strings");
        m.labels.push_back(l.get<std::string>());
      }
    }
    if (spec.contains("description")) {
      if (!spec["description"].is_string())
        throw DiagramError(at / "/description", "expected a string");
      m.description = spec["description"].get<std::string>();
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<std::string> metric_columns(const std::vector<MetricSpec>& metrics) {
  std::vector<std::string> out;
  auto add = [&](const Json& element) {
    if (element.is_string())
      out.push_back(element.get<std::string>());
    else
      for (const auto& n : element) out.push_back(n.get<std::string>());
  };
  for (const auto& m : metrics) {
    if (m.list)
      for (const auto& e : m.columns) add(e);
    else
      add(m.columns);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void check_metric_columns(const std::vector<MetricSpec>& metrics,
                          const std::set<std::string>& logged, const SourceLocation& where) {
  for (const auto& m : metrics)
    for (const auto& column : metric_columns({m}))
      if (!logged.count(column))
        throw DiagramError(where / ("/" + m.name),
                           "column '" + column + "' is not logged (add it to \"log\")");
}

}  // namespace flotilla
