#pragma once
// A progress bar on standard error, shown only on a terminal and only once a run
// has taken more than a second.
#include <chrono>

namespace flotilla::cli {

class ProgressBar {
 public:
  ProgressBar(double t_start, double t_final);
  ~ProgressBar();
  void update(double t);

 private:
  double t_start_, t_final_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace flotilla::cli
