#pragma once
#include <fstream>
#include <string>

#include "framework/engine/signal_sink.hpp"

namespace flotilla {

// A file written as a run goes: flush() and close() throw Error naming it and the reason
// (a full disk) if anything could not be written. The destructor flushes what it can.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  void write(const std::string& text) { out_ << text; }
  void flush();
  void close();

 private:
  [[noreturn]] void fail() const;

  std::ofstream out_;
  std::string path_;
};

// Writes "time,<columns>" then one row per output time, each number in the
// shortest form that reads back to the same double (std::to_chars), so that a
// file is byte-identical across runs and loses no precision. Rows are flushed
// regularly, so that a run that fails midway keeps what it logged; a write that fails
// (a full disk) throws Error naming the file.
class CsvSink final : public SignalSink {
 public:
  explicit CsvSink(const std::string& path) : file_(path) {}
  void begin(const std::vector<std::string>& columns) override;
  void row(double time, std::span<const double> values) override;
  void flush() override;
  // Flushes and closes the file; throws Error if anything could not be written.
  void close() { file_.close(); }

 private:
  OutputFile file_;
  std::string line_;
  long rows_since_flush_ = 0;
};

// Writes DIR/events.csv as the run goes: "time,block,event", then one row per block and
// state event (e.g. "1.4278431229270645,ball,falling"), times in the same shortest
// round-trip form as CsvSink's, flushed after each event time.
class CsvEventSink final : public EventSink {
 public:
  explicit CsvEventSink(const std::string& path);
  void event(double time, const std::string& block, const std::string& what) override;
  void flush() override { file_.flush(); }
  // Flushes and closes the file; throws Error if anything could not be written.
  void close() { file_.close(); }

 private:
  OutputFile file_;
  std::string line_;
};

// Appends the shortest round-trip decimal form of x to out.
void append_number(std::string& out, double x);

}  // namespace flotilla
