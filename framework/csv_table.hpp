#pragma once
// A CSV log read back (the files CsvSink writes): named columns of doubles.
#include <map>
#include <string>
#include <vector>

namespace flotilla {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // in header order

  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  // The column called `name`; throws Error naming the known columns if there is none.
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
};

// Reads a CSV file with a header row; throws Error naming the file and line on bad input.
CsvTable read_csv_table(const std::string& path);

}  // namespace flotilla
