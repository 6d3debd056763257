#include "framework/engine/params.hpp"

#include <cmath>
#include <limits>

namespace flotilla {

Params::Params(Json values, std::string where)
    : values_(std::move(values)), where_(std::move(where)) {
  if (!values_.is_object()) throw DiagramError(where_ + ": expected an object of parameters");
}

bool Params::has(const std::string& key) const {
  return values_.contains(key);
}

DiagramError Params::error(const std::string& key, const std::string& what) const {
  return DiagramError(where_ + "/" + key + ": " + what);
}

const Json& Params::require(const std::string& key, const char* expected) const {
  auto it = values_.find(key);
  if (it == values_.end())
    throw DiagramError(where_ + ": missing parameter '" + key + "' (expected " + expected + ")");
  return *it;
}

const Json& Params::raw(const std::string& key) const {
  return require(key, "a value");
}

double Params::number_at(const Json& value, const std::string& path, const char* expected) const {
  if (!value.is_number())
    throw DiagramError(where_ + "/" + path + ": expected " + expected + ", got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x))
    throw DiagramError(where_ + "/" + path + ": expected a finite number, got " + value.dump());
  return x;
}

double Params::scalar(const std::string& key) const {
  return number_at(require(key, "a number"), key, "a number");
}

double Params::scalar(const std::string& key, double fallback) const {
  return has(key) ? scalar(key) : fallback;
}

std::int64_t Params::integer(const std::string& key) const {
  const Json& v = require(key, "an integer");
  const double x = number_at(v, key, "an integer");
  if (std::floor(x) != x || std::fabs(x) > 9007199254740992.0)
    throw error(key, "expected an integer, got " + v.dump());
  return v.is_number_integer() ? v.get<std::int64_t>() : static_cast<std::int64_t>(x);
}

std::int64_t Params::integer(const std::string& key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}

void Params::check_not_too_large(const Json& value, const std::string& path) const {
  if (value.is_number() && value.get<double>() > static_cast<double>(kMaxPortWidth))
    throw DiagramError(where_ + "/" + path + ": " + value.dump() + " is too large (at most " +
                       std::to_string(kMaxPortWidth) + ")");
}

int Params::width(const std::string& key) const {
  check_not_too_large(require(key, "an integer"), key);
  const std::int64_t w = integer(key);
  if (w < 1) throw error(key, "expected a width >= 1, got " + raw(key).dump());
  return static_cast<int>(w);
}

int Params::width(const std::string& key, int fallback) const {
  return has(key) ? width(key) : fallback;
}

std::vector<int> Params::widths(const std::string& key) const {
  const Json& v = raw(key);
  const Json items = v.is_array() ? v : Json::array({v});
  if (items.empty()) throw error(key, "expected a non-empty array of integers, got " + v.dump());
  std::vector<int> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string path = v.is_array() ? key + "/" + std::to_string(i) : key;
    const Json& x = items[i];
    check_not_too_large(x, path);
    const double d = x.is_number() ? x.get<double>() : 0.5;
    if (std::floor(d) != d || d < 1)
      throw DiagramError(where_ + "/" + path + ": expected an integer >= 1, got " + x.dump());
    out.push_back(static_cast<int>(d));
  }
  return out;
}

bool Params::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const Json& v = values_.at(key);
  if (!v.is_boolean()) throw error(key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

std::string Params::string(const std::string& key) const {
  const Json& v = require(key, "a string");
  if (!v.is_string()) throw error(key, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

std::string Params::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

Eigen::VectorXd Params::vector(const std::string& key) const {
  const Json& v = require(key, "a number or an array of numbers");
  if (v.is_number()) return Eigen::VectorXd::Constant(1, number_at(v, key, "a number"));
  if (!v.is_array() || v.empty())
    throw error(key, "expected a non-empty array of numbers, got " + v.dump());
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = number_at(v[i], key + "/" + std::to_string(i), "a number");
  return out;
}

Eigen::VectorXd Params::vector(const std::string& key, int size) const {
  const Json& v = require(key, "a number or an array of numbers");
  if (v.is_number()) return Eigen::VectorXd::Constant(size, number_at(v, key, "a number"));
  Eigen::VectorXd out = vector(key);
  if (out.size() != size)
    throw error(key,
                "expected " + std::to_string(size) + " numbers, got " + std::to_string(out.size()));
  return out;
}

Eigen::MatrixXd Params::matrix(const std::string& key) const {
  const Json& v = require(key, "a matrix (an array of rows)");
  if (v.is_number()) return Eigen::MatrixXd::Constant(1, 1, number_at(v, key, "a number"));
  if (!v.is_array() || v.empty() || !v[0].is_array() || v[0].empty())
    throw error(key,
                "expected a matrix as an array of rows, e.g. [[1, 0], [0, 1]], got " + v.dump());
  const auto rows = v.size();
  const auto cols = v[0].size();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows; ++i) {
    const std::string row_path = key + "/" + std::to_string(i);
    if (!v[i].is_array() || v[i].size() != cols)
      throw DiagramError(where_ + "/" + row_path + ": expected a row of " + std::to_string(cols) +
                         " numbers (every row as long as the first), got " + v[i].dump());
    for (std::size_t j = 0; j < cols; ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          number_at(v[i][j], row_path + "/" + std::to_string(j), "a number");
  }
  return out;
}

Eigen::MatrixXd Params::matrix(const std::string& key, int rows, int cols) const {
  Eigen::MatrixXd m = matrix(key);
  if (m.rows() != rows || m.cols() != cols)
    throw error(key, "expected a " + std::to_string(rows) + "x" + std::to_string(cols) +
                         " matrix, got " + std::to_string(m.rows()) + "x" +
                         std::to_string(m.cols()));
  return m;
}

SampleTime Params::sample_time(const std::string& key) const {
  const Json& v = require(key, "a period or [period, offset]");
  SampleTime st;
  if (v.is_number()) {
    st.period = number_at(v, key, "a period");
  } else if (v.is_array() && v.size() == 2) {
    st.period = number_at(v[0], key + "/0", "a period");
    st.offset = number_at(v[1], key + "/1", "an offset");
  } else {
    throw error(key, "expected a period or [period, offset], got " + v.dump());
  }
  if (!(st.period > 0.0)) throw error(key, "the sample period must be positive, got " + v.dump());
  if (st.offset < 0.0 || st.offset >= st.period)
    throw error(key, "the sample offset must satisfy 0 <= offset < period, got " + v.dump());
  return st;
}

}  // namespace flotilla
