#pragma once

#include <cstdint>

namespace spp::integrate {

struct StepStatistics {
  std::int64_t accepted = 0;
  std::int64_t rejected = 0;
  std::int64_t evaluations = 0;  // right-hand-side calls
};

}  // namespace spp::integrate
