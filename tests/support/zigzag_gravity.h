#pragma once

#include "model/full_model.h"
#include "support/parameters.h"

namespace spp::test {

// The integrator tests' problem: zigzag-1 under gravity (gamma 3, kappa 0.2,
// g 0.9) from a state away from its attractor, so every variable moves.
inline model::Parameters zigzagGravity() { return params(3.0, 0.2, 0.9); }

inline model::FullModel::State zigzagGravityStart() {
  model::FullModel::State y;
  y << 0.0, 0.0, 0.5, 0.1, 0.1, 0.0;
  return y;
}

}  // namespace spp::test
