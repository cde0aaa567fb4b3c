#include "model/polar_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/angles.h"

namespace spp::model {
namespace {

TEST(PolarView, RangesFollowTheSpec) {
  PolarView view;
  for (double phi = -7.0; phi < 7.0; phi += 0.37) {
    for (double theta = -4.0; theta < 4.0; theta += 0.41) {
      const TensorComponents t = toTensor(1.3, phi, 0.7, theta);
      const PolarState p = view(t.v1, t.v2, t.s11, t.s12);
      EXPECT_NEAR(p.v, 1.3, 1e-14);
      EXPECT_NEAR(p.s, 0.7, 1e-14);
      EXPECT_GE(p.phi, 0.0);
      EXPECT_LT(p.phi, kTwoPi);
      EXPECT_GE(p.theta, 0.0);
      EXPECT_LT(p.theta, kPi);
      EXPECT_GE(p.psi, 0.0);
      EXPECT_LT(p.psi, kPi);
      EXPECT_NEAR(std::remainder(p.phi - phi, kTwoPi), 0.0, 1e-12);
      // n and -n are the same axis: theta is defined modulo pi.
      EXPECT_NEAR(std::remainder(p.theta - theta, kPi), 0.0, 1e-12);
      EXPECT_NEAR(std::remainder(p.psi - (theta - phi), kPi), 0.0, 1e-12);
    }
  }
}

TEST(PolarView, SIsTheDeformationOfNnMinusHalfIdentity) {
  // S = s (n n - I/2) with n = (cos theta, sin theta).
  const double s = 0.9, theta = 0.3;
  const TensorComponents t = toTensor(1.0, 0.0, s, theta);
  EXPECT_NEAR(t.s11, s * (std::cos(theta) * std::cos(theta) - 0.5), 1e-15);
  EXPECT_NEAR(t.s12, s * std::cos(theta) * std::sin(theta), 1e-15);
}

TEST(PolarView, KeepsTheLastAngleWhereTheMagnitudeIsZero) {
  PolarView view;
  view(0.0, 2.0, 0.0, 0.5);  // phi = pi/2, theta = pi/4
  const PolarState p = view(0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(p.v, 0.0);
  EXPECT_EQ(p.s, 0.0);
  EXPECT_NEAR(p.phi, kPi / 2, 1e-15);
  EXPECT_NEAR(p.theta, kPi / 4, 1e-15);
  EXPECT_NEAR(p.psi, 3 * kPi / 4, 1e-15);
}

TEST(Angles, WrapNeverReturnsThePeriod) {
  EXPECT_EQ(wrap(-1e-18, kTwoPi), 0.0);
  EXPECT_EQ(wrap(kTwoPi, kTwoPi), 0.0);
  EXPECT_NEAR(wrap(-0.5, kPi), kPi - 0.5, 1e-15);
}

}  // namespace
}  // namespace spp::model
