#pragma once
// Where logged rows go: a CSV file as the run goes (framework/io/csv_sink.hpp), memory
// (MemorySink: the sweeps' logs, the metrics of a run, tests), or both (TeeSink).
#include <span>
#include <string>
#include <vector>

namespace flotilla {

class SignalSink {
 public:
  virtual ~SignalSink() = default;
  virtual void begin(const std::vector<std::string>& columns) = 0;  // "time" is implied first
  virtual void row(double time, std::span<const double> values) = 0;
  virtual void flush() {}
};

// Where a run's state events go, as they happen: one per block and event time, named
// by the crossings (e.g. "falling"; framework/io/csv_sink.hpp writes DIR/events.csv).
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void event(double time, const std::string& block, const std::string& what) = 0;
  virtual void flush() {}
};

// Hands every event to two sinks: a run's events.csv and the caller's.
class TeeEventSink final : public EventSink {
 public:
  TeeEventSink(EventSink& first, EventSink& second) : first_(first), second_(second) {}
  void event(double time, const std::string& block, const std::string& what) override {
    first_.event(time, block, what);
    second_.event(time, block, what);
  }
  void flush() override {
    first_.flush();
    second_.flush();
  }

 private:
  EventSink& first_;
  EventSink& second_;
};

// Every event, in memory.
class MemoryEventSink final : public EventSink {
 public:
  struct Event {
    double time = 0.0;
    std::string block;
    std::string what;
  };
  void event(double time, const std::string& block, const std::string& what) override {
    events_.push_back({time, block, what});
  }
  const std::vector<Event>& events() const { return events_; }

 private:
  std::vector<Event> events_;
};

// Every row, in memory.
class MemorySink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>& columns) override { columns_ = columns; }
  void row(double time, std::span<const double> values) override {
    times_.push_back(time);
    rows_.emplace_back(values.begin(), values.end());
  }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& times() const { return times_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  // Column `name` over time; throws std::out_of_range if there is none.
  std::vector<double> column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> times_;
  std::vector<std::vector<double>> rows_;
};

// Hands every row to two sinks: a run's CSV file and the in-memory log its metrics read.
class TeeSink final : public SignalSink {
 public:
  TeeSink(SignalSink& first, SignalSink& second) : first_(first), second_(second) {}
  void begin(const std::vector<std::string>& columns) override {
    first_.begin(columns);
    second_.begin(columns);
  }
  void row(double time, std::span<const double> values) override {
    first_.row(time, values);
    second_.row(time, values);
  }
  void flush() override {
    first_.flush();
    second_.flush();
  }

 private:
  SignalSink& first_;
  SignalSink& second_;
};

}  // namespace flotilla
