#include "apps/flotilla/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace flotilla::cli {

ProgressBar::ProgressBar(double t_start, double t_final)
    : t_start_(t_start),
      t_final_(t_final),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fputs("\n", stderr);
}

void ProgressBar::update(double t) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
    return;
  last_ = now;
  shown_ = true;
  const double fraction = std::clamp((t - t_start_) / (t_final_ - t_start_), 0.0, 1.0);
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(fraction * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
  bar[kWidth] = '\0';
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r[%s] %3.0f%%  t = %.2f / %.2f s  (%.1f s)", bar, 100.0 * fraction, t,
               t_final_, elapsed);
  std::fflush(stderr);
}

}  // namespace flotilla::cli
