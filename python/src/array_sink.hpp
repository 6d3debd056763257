#pragma once
// A run's log as one block of memory, row after row (time, then the logged columns), that
// becomes a NumPy array without a copy: the Python API's signals (no Python object per
// sample).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "framework/engine/csv_table.hpp"
#include "framework/engine/signal_sink.hpp"

namespace flotilla::python {

class ArraySink final : public SignalSink {
 public:
  // `expected_rows`: room reserved up front (the output grid's length), so that a run
  // rarely moves its log.
  explicit ArraySink(std::size_t expected_rows = 0) : expected_rows_(expected_rows) {}

  void begin(const std::vector<std::string>& columns) override {
    columns_ = columns;
    data_.clear();
    data_.reserve(expected_rows_ * width());
  }
  void row(double time, std::span<const double> values) override {
    data_.push_back(time);
    data_.insert(data_.end(), values.begin(), values.end());
  }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t width() const { return columns_.size() + 1; }  // "time" first
  std::size_t rows() const { return data_.size() / width(); }
  // The rows, row-major; moved out (the sink is empty after).
  std::vector<double> take_data() { return std::move(data_); }

  // The log as a table ("time", then the columns), for the metrics.
  CsvTable table() const {
    CsvTable t;
    t.header.push_back("time");
    t.header.insert(t.header.end(), columns_.begin(), columns_.end());
    t.columns.assign(width(), std::vector<double>(rows()));
    for (std::size_t r = 0; r < rows(); ++r)
      for (std::size_t c = 0; c < width(); ++c) t.columns[c][r] = data_[r * width() + c];
    return t;
  }

 private:
  std::size_t expected_rows_;
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace flotilla::python
