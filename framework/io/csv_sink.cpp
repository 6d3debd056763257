#include "framework/io/csv_sink.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "framework/engine/error.hpp"

namespace flotilla {

void append_number(std::string& out, double x) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, end);
}

OutputFile::OutputFile(const std::string& path)
    : out_(path, std::ios::binary | std::ios::trunc), path_(path) {
  if (!out_) fail();
}

OutputFile::~OutputFile() {
  if (out_.is_open()) out_.flush();
}

void OutputFile::flush() {
  errno = 0;
  out_.flush();
  if (!out_) fail();
}

void OutputFile::close() {
  errno = 0;
  out_.close();
  if (!out_) fail();
}

void OutputFile::fail() const {
  const int error = errno;
  throw Error("cannot write '" + path_ + "'" +
              (error != 0 ? ": " + std::string(std::strerror(error)) : std::string()));
}

void CsvSink::begin(const std::vector<std::string>& columns) {
  line_ = "time";
  for (const auto& c : columns) line_ += "," + c;
  line_ += "\n";
  file_.write(line_);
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
  file_.write(line_);
  if (++rows_since_flush_ >= 256) flush();
}

void CsvSink::flush() {
  rows_since_flush_ = 0;
  file_.flush();
}

CsvEventSink::CsvEventSink(const std::string& path) : file_(path) {
  file_.write("time,block,event\n");
  file_.flush();
}

void CsvEventSink::event(double time, const std::string& block, const std::string& what) {
  line_.clear();
  append_number(line_, time);
  line_ += ',';
  line_ += block;
  line_ += ',';
  line_ += what;
  line_ += '\n';
  file_.write(line_);
}

}  // namespace flotilla
