#include "framework/engine/signal_sink.hpp"

#include <stdexcept>

namespace flotilla {

std::vector<double> MemorySink::column(const std::string& name) const {
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == name) {
      std::vector<double> out;
      out.reserve(rows_.size());
      for (const auto& r : rows_) out.push_back(r[j]);
      return out;
    }
  throw std::out_of_range("no logged column '" + name + "'");
}

}  // namespace flotilla
