#include "analysis/winding_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/angles.h"
#include "support/parameters.h"

namespace spp::analysis {
namespace {

model::Parameters gravity(double gamma, double kappa, double g) {
  return test::params(gamma, kappa, g);
}

// Moving across the gravity-like force (phi = 0 or pi, where q = 0 and
// v^2 = gamma / (1 + B cos^2 2psi)), eq (3-1.3) turns phi by
// -B v^2 cos 2psi sin 2psi -+ g / v: an orbit can cross phi = 0 the way it
// crosses phi = pi only while g < max over psi of B v^3 |cos 2psi sin 2psi|.
double crossingBound(double gamma, double kappa) {
  const model::Parameters p = gravity(gamma, kappa, 0.0);
  const double b = model::couplingB(p);
  double most = 0;
  for (int j = 0; j <= 100000; ++j) {
    const double psi = model::kPi * j / 100000;
    const double c = std::cos(2 * psi), s = std::sin(2 * psi);
    most = std::max(most, b * std::pow(gamma / (1 + b * c * c), 1.5) * std::abs(c * s));
  }
  return most;
}

TEST(WindingBound, NoWindingAcrossAStrongGravityLikeForce) {
  for (const double kappa : {0.2, 0.75}) {
    for (const double gamma : {1.0, 3.0, 4.0}) {
      const double bound = crossingBound(gamma, kappa);
      EXPECT_FALSE(windingPossible(model::ReducedModel(gravity(gamma, kappa, 1.01 * bound))))
          << "gamma " << gamma << ", kappa " << kappa << ", bound " << bound;
    }
  }
  // The bound the line's rows are spared above, at gamma 3 of Fig 1(b).
  EXPECT_NEAR(crossingBound(3.0, 0.75), 0.70, 0.01);
}

TEST(WindingBound, WindingWhereOrbitsWind) {
  // The free particle circles (gamma > gamma_c), circular-drift at gamma 3,
  // g 0.2 (kappa 0.75) and g 1.3 (kappa 0.2); circular under the
  // electric-like force at gamma 3, h 0.3.
  EXPECT_TRUE(windingPossible(model::ReducedModel(gravity(3.0, 0.75, 0.0))));
  EXPECT_TRUE(windingPossible(model::ReducedModel(gravity(3.0, 0.75, 0.2))));
  EXPECT_TRUE(windingPossible(model::ReducedModel(gravity(3.0, 0.2, 1.3))));
  model::Parameters electric = gravity(3.0, 0.5, 0.0);
  electric.h = 0.3;
  EXPECT_TRUE(windingPossible(model::ReducedModel(electric)));
}

TEST(WindingBound, NoWindingWithoutSelfPropulsionUnderGravity) {
  // gamma <= 0: no speed across the force, where the reduction is singular.
  EXPECT_FALSE(windingPossible(model::ReducedModel(gravity(-0.2, 0.75, 0.5))));
}

}  // namespace
}  // namespace spp::analysis
