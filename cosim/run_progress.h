#pragma once
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace standoff::cosim {

// Progress on stderr: a bar on a terminal, a line every 10 % otherwise.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(enabled && ::isatty(STDERR_FILENO)) {}
  void update(double t, double total) {
    if (!enabled_) return;
    const int pct = static_cast<int>(100.0 * std::min(1.0, t / total));
    if (tty_) {
      if (pct == last_) return;
      const int filled = pct * 30 / 100;
      std::fprintf(stderr, "\rstandoff run [%s%s] %3d%%  t = %.0f / %.0f s",
                   std::string(filled, '#').c_str(), std::string(30 - filled, '.').c_str(), pct, t,
                   total);
      std::fflush(stderr);
    } else if (pct / 10 != last_ / 10) {
      std::fprintf(stderr, "standoff run: %d%% (t = %.0f of %.0f s)\n", pct, t, total);
    }
    last_ = pct;
  }
  void done() {
    if (tty_ && last_ >= 0) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_, tty_;
  int last_ = -1;
};

}  // namespace standoff::cosim
