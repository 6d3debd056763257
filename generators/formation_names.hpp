#pragma once
// How a formation diagram names its vessel blocks, their ports and signal elements; shared
// by the blocks and connections (formation.cpp) and the log (formation_log.cpp).
#include <string>

namespace flotilla::generators {

inline std::string vessel_name(int i) {
  return "vessel" + std::to_string(i);
}

// "block.name"
inline std::string port(const std::string& block, const std::string& name) {
  return block + "." + name;
}

// "signal[index]"
inline std::string element(const std::string& signal, int index) {
  return signal + "[" + std::to_string(index) + "]";
}

}  // namespace flotilla::generators
