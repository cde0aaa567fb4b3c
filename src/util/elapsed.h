#pragma once

#include <chrono>

namespace spp::util {

using SteadyClock = std::chrono::steady_clock;

// Wall-clock seconds since `start`, on the clock that never jumps.
inline double secondsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace spp::util
