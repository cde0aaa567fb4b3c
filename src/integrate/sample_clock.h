#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace spp::integrate {

// Sample times first + k * every, k = 0 .. count - 1, each computed as a
// product rather than a running sum so that no rounding accumulates.
class SampleClock {
 public:
  SampleClock(double first, double every, double last)
      : first_(first), every_(every), count_(countOf(first, every, last)) {}

  std::int64_t count() const { return count_; }
  double time(std::int64_t k) const { return first_ + static_cast<double>(k) * every_; }
  double last() const { return time(count_ - 1); }

 private:
  double first_;
  double every_;
  std::int64_t count_;

  static std::int64_t countOf(double first, double every, double last) {
    // The relative slack keeps a last sample that rounding puts a hair
    // beyond `last` (duration 1, every 0.1: 10.000000000000002 steps).
    const double steps = std::floor((last - first) / every * (1.0 + 1e-12) + 1e-9);
    // Inputs are checked against far smaller limits before a run; this
    // keeps the cast defined whatever a caller passes.
    if (!(steps >= 0.0 && steps < 4e18)) {
      throw std::invalid_argument("a sample clock of " + std::to_string(steps) + " samples");
    }
    return static_cast<std::int64_t>(steps) + 1;
  }
};

}  // namespace spp::integrate
