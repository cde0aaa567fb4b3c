#include "analysis/phase_fixed_points.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "analysis/analytic.h"
#include "model/angles.h"
#include "support/parameters.h"

namespace spp::analysis {
namespace {

using model::kPi;

using test::params;

const PhaseFixedPoint* near(const std::vector<PhaseFixedPoint>& points, double phi, double psi) {
  for (const PhaseFixedPoint& p : points) {
    if (std::abs(std::remainder(p.phi - phi, 2 * kPi)) < 1e-7 &&
        std::abs(std::remainder(p.psi - psi, kPi)) < 1e-7) {
      return &p;
    }
  }
  return nullptr;
}

// Section 6: (pi/2, pi/2) is a saddle and (3pi/2, pi/2) - the straight fall -
// is stable above g* and unstable below it (kappa = 0.75, B = 1/3 < 1).
TEST(PhaseFixedPoints, GravityLikeForce) {
  for (double gamma : {2.0, 3.0}) {
    const double gStar = hopfForceGravity(params(gamma, 0.75, 0, 0));
    for (double g : {0.9 * gStar, 1.1 * gStar}) {
      const auto points = findPhaseFixedPoints(model::ReducedModel(params(gamma, 0.75, g, 0)));
      const PhaseFixedPoint* fall = near(points, 3 * kPi / 2, kPi / 2);
      ASSERT_TRUE(fall) << "gamma " << gamma << " g " << g;
      EXPECT_EQ(fall->stability, g > gStar ? Stability::kStable : Stability::kUnstable)
          << "gamma " << gamma << " g " << g << " g* " << gStar;
      EXPECT_LE(points.size(), 2u);
    }
    // The saddle exists while the cubic has a root there (q0^2 <= p0^3).
    const auto points = findPhaseFixedPoints(model::ReducedModel(params(gamma, 0.75, 0.5, 0)));
    ASSERT_EQ(points.size(), 2u) << "the two fixed points of section 6";
    const PhaseFixedPoint* saddle = near(points, kPi / 2, kPi / 2);
    ASSERT_TRUE(saddle) << "gamma " << gamma;
    EXPECT_EQ(saddle->stability, Stability::kSaddle);
  }
}

// Section 7: four fixed points at (n pi/2, psi0), psi0 as eq (3-2.100) says;
// (pi/2, psi0), (3pi/2, psi0) saddles; (0, psi0), (pi, psi0) stable above h_H,
// unstable below; trace and determinant as eqs (3-2.10)-(3-2.14).
TEST(PhaseFixedPoints, ElectricLikeForce) {
  const double gamma = 3.0, kappa = 0.5;
  const model::Parameters base = params(gamma, kappa, 0, 0);
  const double hH = hopfForceElectric(base), hStar = elongationFlipForce(base);
  const double bb = model::couplingB(base), gc = gammaC(base);
  for (double h : {0.6, 1.3, 2.0}) {  // below h_H; between h_H and h*; above h*
    const model::Parameters p = params(gamma, kappa, 0, h);
    const auto points = findPhaseFixedPoints(model::ReducedModel(p));
    EXPECT_EQ(points.size(), 4u) << "h = " << h;
    const double psiEven = h > hStar ? 0.0 : kPi / 2;
    for (int n = 0; n < 4; ++n) {
      const double psi0 = n % 2 == 0 ? psiEven : kPi / 2;
      const PhaseFixedPoint* fp = near(points, n * kPi / 2, psi0);
      ASSERT_TRUE(fp) << "n = " << n << ", h = " << h;
      const double sign = n % 2 == 0 ? 1.0 : -1.0;
      EXPECT_NEAR(fp->jacobian.trace(), (2 * bb * (gamma - gc) + sign * p.a * h / kappa) / (1 + bb),
                  1e-6);
      EXPECT_NEAR(fp->jacobian.determinant(), -sign * p.a * h, 1e-6);
      if (n % 2 == 1) {
        EXPECT_EQ(fp->stability, Stability::kSaddle) << "n = " << n << ", h = " << h;
      } else {
        EXPECT_EQ(fp->stability, h > hH ? Stability::kStable : Stability::kUnstable)
            << "n = " << n << ", h = " << h;
      }
    }
  }
}

TEST(PhaseFixedPoints, ClassifiesByTraceAndDeterminant) {
  EXPECT_EQ(classify((Eigen::Matrix2d() << -1, 0, 0, -2).finished()), Stability::kStable);
  EXPECT_EQ(classify((Eigen::Matrix2d() << 1, 3, -3, 1).finished()), Stability::kUnstable);
  EXPECT_EQ(classify((Eigen::Matrix2d() << 1, 0, 0, -2).finished()), Stability::kSaddle);
  EXPECT_EQ(classify((Eigen::Matrix2d() << 0, 1, -1, 0).finished()), Stability::kNeutral);
}

}  // namespace
}  // namespace spp::analysis
