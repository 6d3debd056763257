#pragma once
// A sink that keeps only the row count: a benchmark measures the simulation, not the disk.
#include "framework/engine/signal_sink.hpp"

namespace flotilla::bench {

class CountingSink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, std::span<const double>) override { ++rows_; }
  long rows() const { return rows_; }

 private:
  long rows_ = 0;
};

}  // namespace flotilla::bench
