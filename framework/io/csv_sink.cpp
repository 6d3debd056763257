#include "framework/io/csv_sink.hpp"

#include <charconv>

#include "framework/engine/error.hpp"

namespace flotilla {

void append_number(std::string& out, double x) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, end);
}

CsvSink::CsvSink(const std::string& path)
    : out_(path, std::ios::binary | std::ios::trunc), path_(path) {
  if (!out_) throw Error("cannot write '" + path + "'");
}

CsvSink::~CsvSink() {
  out_.flush();
}

void CsvSink::begin(const std::vector<std::string>& columns) {
  line_ = "time";
  for (const auto& c : columns) line_ += "," + c;
  line_ += "\n";
  out_ << line_;
  flush();
}

void CsvSink::row(double time, std::span<const double> values) {
  line_.clear();
  append_number(line_, time);
  for (double v : values) {
    line_ += ',';
    append_number(line_, v);
  }
  line_ += '\n';
  out_ << line_;
  if (++rows_since_flush_ >= 256) flush();
}

void CsvSink::flush() {
  out_.flush();
  rows_since_flush_ = 0;
  if (!out_) throw Error("writing '" + path_ + "' failed");
}

}  // namespace flotilla
