#include "model/polar_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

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

// wrap and remainderOf skip their libm call for angles within a period (half
// a period for remainderOf); every result, signed zeros and NaN included, is
// the bits the call alone gives, at the edges of the shortcut and beside
// them.
TEST(Angles, ShortcutsGiveTheBitsOfTheLibmCalls) {
  auto byFmod = [](double x, double period) {
    double r = std::fmod(x, period);
    if (r < 0.0) r += period;
    if (r >= period) r = 0.0;
    return r;
  };
  auto sameBits = [](double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (const double period : {kPi, kTwoPi}) {
    std::vector<double> xs{0.0,    -0.0,    NAN,    inf,          -inf,
                           1e-300, -1e-300, -1e-18, 3.0 * period, -7.5 * period};
    for (const double edge : {period, -period, 0.5 * period, -0.5 * period}) {
      xs.push_back(edge);
      xs.push_back(std::nextafter(edge, inf));
      xs.push_back(std::nextafter(edge, -inf));
    }
    for (const double x : xs) {
      EXPECT_TRUE(sameBits(wrap(x, period), byFmod(x, period))) << x << " mod " << period;
      EXPECT_TRUE(sameBits(remainderOf(x, period), std::remainder(x, period)))
          << x << " rem " << period;
    }
  }
}

}  // namespace
}  // namespace spp::model
