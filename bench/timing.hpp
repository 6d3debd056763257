#pragma once
// Small timing helpers for the benchmark: a wall clock and medians of repeated runs.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace flotilla::bench {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Where a part of the benchmark writes its generated diagrams: `given`, or else the
// temporary directory's `name`; created.
inline std::filesystem::path work_directory(const std::string& given, const std::string& name) {
  const std::filesystem::path directory =
      given.empty() ? std::filesystem::temp_directory_path() / name : std::filesystem::path(given);
  std::filesystem::create_directories(directory);
  return directory;
}

inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace flotilla::bench
