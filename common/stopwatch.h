#pragma once
// Wall time, for progress, ETAs and time limits only (never for results): a monotonic clock, so a
// clock change cannot fire a timeout or freeze one.
#include <chrono>

namespace standoff::common {

using SteadyClock = std::chrono::steady_clock;

inline double secondsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace standoff::common
