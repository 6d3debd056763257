#pragma once
// Typed access to one block's parameters, as given in a diagram file.
//
// Values arrive resolved (references to diagram parameters and expressions are
// evaluated by the loader), so a Params holds plain JSON numbers, arrays and
// strings. Every accessor that finds a missing or mistyped value throws a
// DiagramError naming the file, the JSON path of the value and what was expected.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/error.hpp"
#include "framework/engine/sample_time.hpp"

namespace flotilla {

using Json = nlohmann::ordered_json;

// The largest size a parameter may give: a port width, a number of inputs or of basis
// functions. It keeps a diagram from asking for more memory than a run could use.
inline constexpr int kMaxPortWidth = 10'000'000;

class Params {
 public:
  // `where` locates the parameter object, e.g. "diagrams/a.json: /blocks/3/params".
  explicit Params(Json values = Json::object(), std::string where = "parameters");

  bool has(const std::string& key) const;

  double scalar(const std::string& key) const;
  double scalar(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;

  // A size (a port width, a number of basis functions, ...): an integer from 1 to
  // kMaxPortWidth. Refuses a larger number with "<where>/<key>: <value> is too large (at
  // most 10000000)" and one below 1 with "expected a width >= 1".
  int width(const std::string& key) const;
  int width(const std::string& key, int fallback) const;
  // A non-empty array of such sizes (a single integer is a list of one).
  std::vector<int> widths(const std::string& key) const;

  // A vector: a JSON array of numbers, or a number (a vector of length 1).
  Eigen::VectorXd vector(const std::string& key) const;
  // A vector of exactly `size` entries; a single number stands for `size` equal entries.
  Eigen::VectorXd vector(const std::string& key, int size) const;
  // A matrix: an array of rows, each an array of numbers of one length.
  Eigen::MatrixXd matrix(const std::string& key) const;
  Eigen::MatrixXd matrix(const std::string& key, int rows, int cols) const;

  // A sample time: a number (the period, offset 0) or [period, offset], with
  // period > 0 and 0 <= offset < period.
  SampleTime sample_time(const std::string& key) const;

  const Json& raw(const std::string& key) const;
  const Json& values() const { return values_; }
  const std::string& where() const { return where_; }

  // An error about one parameter: "<where>/<key>: <what>".
  DiagramError error(const std::string& key, const std::string& what) const;

 private:
  const Json& require(const std::string& key, const char* expected) const;
  void check_not_too_large(const Json& value, const std::string& path) const;
  double number_at(const Json& value, const std::string& path, const char* expected) const;

  Json values_;
  std::string where_;
};

}  // namespace flotilla
