#pragma once

#include <chrono>

namespace tp {

// Wall time for the per-module timings hosts and plugins report (ms, steady clock).
using SteadyClock = std::chrono::steady_clock;

inline double msSince(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

}  // namespace tp
