#include "batch/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace standoff::batch {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

double estimatedRemainingSeconds(const BatchProgress& p) {
  const int remaining = p.total - p.recorded;
  if (remaining <= 0) return 0.0;
  if (p.finished_session <= 0) return -1.0;
  return p.elapsed_s / p.finished_session * remaining;
}

namespace {
std::string status(const BatchProgress& p) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%d/%d done, %d failed, %d running, %s elapsed, ETA %s",
                p.recorded, p.total, p.failed, p.running, formatDuration(p.elapsed_s).c_str(),
                formatDuration(estimatedRemainingSeconds(p)).c_str());
  return buffer;
}
}  // namespace

std::string progressBar(const BatchProgress& p, int width) {
  const std::string text = status(p);
  const int bar = std::max(10, std::min(40, width - static_cast<int>(text.size()) - 4));
  const int filled = p.total > 0 ? bar * p.recorded / p.total : bar;
  return "[" + std::string(filled, '#') + std::string(bar - filled, '.') + "] " + text;
}

std::string progressLine(const BatchProgress& p) { return "batch: " + status(p); }

}  // namespace standoff::batch
