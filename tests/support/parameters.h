#pragma once

#include "model/parameters.h"

namespace spp::test {

// The paper's a = -1, b = -0.5 with the given gamma, kappa and forces.
inline model::Parameters params(double gamma, double kappa, double g = 0.0, double h = 0.0) {
  model::Parameters p;
  p.gamma = gamma;
  p.kappa = kappa;
  p.g = g;
  p.h = h;
  return p;
}

}  // namespace spp::test
