#pragma once

#include <cmath>
#include <numbers>

namespace spp::model {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// x folded into [0, period); never returns period itself.
inline double wrap(double x, double period) {
  // An angle already within a period either side (every atan2 of a sample,
  // several a sample) skips fmod, which is exact and would return x itself:
  // the same result without the call.
  if (x >= 0.0 && x < period) return x;
  if (x < 0.0 && x > -period) {
    const double r = x + period;
    return r >= period ? 0.0 : r;
  }
  double r = std::fmod(x, period);
  if (r < 0.0) r += period;
  if (r >= period) r = 0.0;
  return r;
}

// std::remainder(x, period): x less the nearest multiple of period. Where
// |x| <= period / 2 that multiple is 0 and the result x itself, so the call
// (a twelfth of a sweep's time, once a sample in the classifier's unwrapping)
// is skipped: the same result.
inline double remainderOf(double x, double period) {
  return std::abs(x) <= 0.5 * period ? x : std::remainder(x, period);
}

}  // namespace spp::model
