#include "framework/studies/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

// The rows of the window.
std::pair<std::size_t, std::size_t> window(const MetricSpec& m, const CsvTable& log) {
  const auto& t = log.column("time");
  if (t.empty()) throw Error("metric '" + m.name + "': the log has no rows");
  double from = m.from.value_or(-INFINITY);
  const double to = m.to.value_or(INFINITY);
  if (m.last) from = t.back() - *m.last;
  const double eps = 1e-9 * std::max(1.0, std::fabs(t.back()));
  std::size_t begin = 0;
  while (begin < t.size() && t[begin] < from - eps) ++begin;
  std::size_t end = begin;
  while (end < t.size() && t[end] <= to + eps) ++end;
  if (begin == end)
    throw Error("metric '" + m.name + "': no logged rows in its window [" + format_number(from) +
                ", " + format_number(to) + "]");
  return {begin, end};
}

double single(MetricOp op, const std::vector<double>& c, std::size_t b, std::size_t e) {
  double acc = 0.0;
  switch (op) {
    case MetricOp::kFinal:
      return c[e - 1];
    case MetricOp::kMax:
      return *std::max_element(c.begin() + static_cast<long>(b), c.begin() + static_cast<long>(e));
    case MetricOp::kMin:
      return *std::min_element(c.begin() + static_cast<long>(b), c.begin() + static_cast<long>(e));
    case MetricOp::kMaxAbs:
      for (std::size_t k = b; k < e; ++k) acc = std::max(acc, std::fabs(c[k]));
      return acc;
    case MetricOp::kMean:
      for (std::size_t k = b; k < e; ++k) acc += c[k];
      return acc / static_cast<double>(e - b);
    case MetricOp::kRms:
      for (std::size_t k = b; k < e; ++k) acc += c[k] * c[k];
      return std::sqrt(acc / static_cast<double>(e - b));
    case MetricOp::kTotalVariation:
      for (std::size_t k = b + 1; k < e; ++k) acc += std::fabs(c[k] - c[k - 1]);
      return acc;
    case MetricOp::kRmsError:
    case MetricOp::kRmsNorm:
      break;
  }
  throw std::logic_error("metric operation needs a group");
}

Json evaluate(const MetricSpec& m, const Json& element, const CsvTable& log) {
  const auto [b, e] = window(m, log);
  if (!element.is_array()) return single(m.op, log.column(element.get<std::string>()), b, e);
  std::vector<const std::vector<double>*> cols;
  for (const auto& n : element) cols.push_back(&log.column(n.get<std::string>()));
  switch (m.op) {
    case MetricOp::kTotalVariation: {
      double sum = 0.0;
      for (const auto* c : cols) sum += single(m.op, *c, b, e);
      return sum;
    }
    case MetricOp::kRmsError: {
      double acc = 0.0;
      for (std::size_t k = b; k < e; ++k) {
        const double d = (*cols[0])[k] - (*cols[1])[k];
        acc += d * d;
      }
      return std::sqrt(acc / static_cast<double>(e - b));
    }
    case MetricOp::kRmsNorm: {
      double acc = 0.0;
      for (std::size_t k = b; k < e; ++k)
        for (const auto* c : cols) acc += (*c)[k] * (*c)[k];
      return std::sqrt(acc / static_cast<double>(e - b));
    }
    default: {
      Json out = Json::array();
      for (const auto* c : cols) out.push_back(single(m.op, *c, b, e));
      return out;
    }
  }
}

}  // namespace

Json compute_metrics(const std::vector<MetricSpec>& metrics, const CsvTable& log) {
  Json out = Json::object();
  for (const auto& m : metrics) {
    try {
      if (!m.list) {
        out[m.name] = evaluate(m, m.columns, log);
      } else {
        Json values = Json::array();
        for (const auto& e : m.columns) values.push_back(evaluate(m, e, log));
        out[m.name] = values;
      }
    } catch (const Error& e) {
      const std::string what = e.what();
      if (what.rfind("metric '", 0) == 0) throw;
      throw Error("metric '" + m.name + "': " + what);
    }
  }
  return out;
}

}  // namespace flotilla
