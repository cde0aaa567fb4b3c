#include "model/cubic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spp::model {
namespace {

double residual(double v, double p, double q) { return v * v * v - 3 * p * v + 2 * q; }

TEST(Cubic, LargestOfThreeRealRoots) {
  // (v - 1)(v - 2)(v + 3) = v^3 - 7v + 6: p = 7/3, q = 3.
  EXPECT_NEAR(largestNonNegativeRoot(7.0 / 3.0, 3.0), 2.0, 1e-14);
  // (v + 1)(v + 2)(v - 3) = v^3 - 7v - 6.
  EXPECT_NEAR(largestNonNegativeRoot(7.0 / 3.0, -3.0), 3.0, 1e-14);
}

TEST(Cubic, SingleRealRootIsPositiveOnlyForNegativeQ) {
  for (double p : {-2.0, -0.1, 0.0, 0.05}) {
    const double v = largestNonNegativeRoot(p, -0.7);
    EXPECT_GT(v, 0.0);
    EXPECT_NEAR(residual(v, p, -0.7), 0.0, 1e-13) << "p = " << p;
    EXPECT_TRUE(std::isnan(largestNonNegativeRoot(p, 0.7))) << "no non-negative root, p = " << p;
  }
}

TEST(Cubic, NoForceGivesTheSquareRootOrZero) {
  EXPECT_NEAR(largestNonNegativeRoot(0.5, 0.0), std::sqrt(1.5), 1e-15);
  EXPECT_EQ(largestNonNegativeRoot(-0.5, 0.0), 0.0);
}

TEST(Cubic, DoubleRootAtTheFold) {
  // q = p^{3/2}: the two positive roots merge at sqrt(p). Just inside the fold
  // they sit sqrt(1e-12) apart, so the root is known to about 1e-6.
  const double p = 0.64, q = std::pow(p, 1.5) * (1 - 1e-12);
  EXPECT_NEAR(largestNonNegativeRoot(p, q), 0.8, 2e-6);
  EXPECT_TRUE(std::isnan(largestNonNegativeRoot(p, std::pow(p, 1.5) * (1 + 1e-9))));
}

TEST(Cubic, ResidualIsRoundOffOverAGrid) {
  for (double p = -1.0; p <= 2.0; p += 0.125) {
    for (double q = -2.0; q <= 2.0; q += 0.0625) {
      const double v = largestNonNegativeRoot(p, q);
      if (std::isnan(v)) continue;
      EXPECT_NEAR(residual(v, p, q), 0.0, 1e-12) << p << " " << q;
      // No larger root: the cubic is increasing beyond v.
      EXPECT_GT(residual(v + 1e-3, p, q), residual(v, p, q) - 1e-12);
    }
  }
}

}  // namespace
}  // namespace spp::model
