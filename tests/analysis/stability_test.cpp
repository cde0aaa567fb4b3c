#include "analysis/stability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analytic.h"
#include "support/parameters.h"
#include "support/tolerances.h"

namespace spp::analysis {
namespace {

using test::params;

double fallingGrowthRate(model::Parameters p, double g) {
  p.g = g;
  const FullModel m(p);
  const auto state = fallingState(m);
  EXPECT_TRUE(state) << "g = " << g;
  return state ? leadingGrowthRate(m, *state) : std::nan("");
}

double electricGrowthRate(model::Parameters p, double h) {
  p.h = h;
  const FullModel m(p);
  const auto state = electricStraightState(m);
  EXPECT_TRUE(state) << "h = " << h;
  return state ? leadingGrowthRate(m, *state) : std::nan("");
}

TEST(Stability, FallingStateIsAFixedPointOfTheFullModel) {
  const model::Parameters p = params(2.0, 0.75, 1.3);
  const FullModel m(p);
  const auto state = fallingState(m);
  ASSERT_TRUE(state);
  EXPECT_LT(m.coreDerivative(*state).norm(), 1e-14);
  EXPECT_NEAR((*state)[1], -fallingSpeed(p), 1e-13);
  EXPECT_NEAR((*state)[0], 0.0, 1e-13);
  EXPECT_GT((*state)[2], 0.0) << "n along x: perpendicular to the fall";
}

// The leading eigenvalue of the full model's Jacobian at the straight-falling
// state crosses zero on the Hopf line g* of eq (N1.5).
TEST(Stability, HopfLineOfTheGravityLikeForce) {
  // kappa = 0.75 (B = 1/3 < 1): stable above g*.
  for (double gamma : {2.0, 3.0, 4.0}) {
    const model::Parameters p = params(gamma, 0.75);
    const double gStar = hopfForceGravity(p);
    ASSERT_TRUE(std::isfinite(gStar));
    EXPECT_GT(fallingGrowthRate(p, 0.99 * gStar), 0.0) << "gamma = " << gamma;
    EXPECT_LT(fallingGrowthRate(p, 1.01 * gStar), 0.0) << "gamma = " << gamma;
    const auto crossing = bisect([&](double g) { return fallingGrowthRate(p, g); }, 0.5 * gStar,
                                 1.5 * gStar, test::kBisection);
    ASSERT_TRUE(crossing);
    EXPECT_NEAR(*crossing, gStar, test::kAnalytic) << "gamma = " << gamma;
    std::printf("kappa 0.75 gamma %g: g* = %.10f, full-model crossing %.10f\n", gamma, gStar,
                *crossing);
  }
  // kappa = 0.2, gamma = 0.1 < gamma_c (B = 1.25 > 1): stable below g*.
  const model::Parameters p = params(0.1, 0.2);
  const double gStar = hopfForceGravity(p);
  ASSERT_TRUE(std::isfinite(gStar));
  EXPECT_LT(fallingGrowthRate(p, 0.99 * gStar), 0.0);
  EXPECT_GT(fallingGrowthRate(p, 1.01 * gStar), 0.0);
  const auto crossing = bisect([&](double g) { return fallingGrowthRate(p, g); }, 0.5 * gStar,
                               1.5 * gStar, test::kBisection);
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(*crossing, gStar, test::kAnalytic);
  std::printf("kappa 0.2 gamma 0.1: g* = %.10f, full-model crossing %.10f\n", gStar, *crossing);
}

TEST(Stability, HopfLineOfTheElectricLikeForce) {
  // kappa = 0.5: the straight motion along E is stable above h_H = |b| (gamma - gamma_c).
  for (double gamma : {1.5, 3.0, 4.0}) {
    const model::Parameters p = params(gamma, 0.5);
    const double hH = hopfForceElectric(p);
    EXPECT_GT(electricGrowthRate(p, 0.99 * hH), 0.0) << "gamma = " << gamma;
    EXPECT_LT(electricGrowthRate(p, 1.01 * hH), 0.0) << "gamma = " << gamma;
    const auto crossing = bisect([&](double h) { return electricGrowthRate(p, h); }, 0.5 * hH,
                                 1.5 * hH, test::kBisection);
    ASSERT_TRUE(crossing);
    EXPECT_NEAR(*crossing, hH, test::kAnalytic) << "gamma = " << gamma;
    std::printf("kappa 0.5 gamma %g: h_H = %.10f, full-model crossing %.10f\n", gamma, hH,
                *crossing);
  }
}

TEST(Stability, ElongationFlipsAtHStar) {
  // n is perpendicular to v (S11 < 0 for v along x) below h* = |b| gamma, parallel above.
  const model::Parameters p = params(3.0, 0.5);
  const double hStar = elongationFlipForce(p);
  auto s11 = [&](double h) {
    model::Parameters q = p;
    q.h = h;
    const auto state = electricStraightState(FullModel(q));
    EXPECT_TRUE(state);
    return state ? (*state)[2] : std::nan("");
  };
  EXPECT_LT(s11(0.9 * hStar), 0.0);
  EXPECT_GT(s11(1.1 * hStar), 0.0);
  const auto flip = bisect(s11, 0.5 * hStar, 1.5 * hStar, test::kBisection);
  ASSERT_TRUE(flip);
  EXPECT_NEAR(*flip, hStar, test::kAnalytic);
}

TEST(Stability, PitchforkFromTheMotionlessState) {
  // gamma < 0: v = 0 loses its stability at h_p = -|b| gamma / B, eq (3-2.19),
  // and the straight motion born there moves at v_pf, eq (3-2.20).
  for (double gamma : {-0.5, -0.2, -1.0}) {
    const model::Parameters p = params(gamma, 0.5);
    const double hp = pitchforkForce(p);
    auto rate = [&](double h) {
      model::Parameters q = p;
      q.h = h;
      const FullModel m(q);
      return leadingGrowthRate(m, motionlessState(m));
    };
    EXPECT_LT(rate(0.99 * hp), 0.0);
    EXPECT_GT(rate(1.01 * hp), 0.0);
    const auto crossing = bisect(rate, 0.5 * hp, 1.5 * hp, test::kBisection);
    ASSERT_TRUE(crossing);
    EXPECT_NEAR(*crossing, hp, test::kAnalytic) << "gamma = " << gamma;
    model::Parameters above = p;
    above.h = 1.2 * hp;
    const auto moving = electricStraightState(FullModel(above));
    ASSERT_TRUE(moving);
    EXPECT_NEAR((*moving)[0], pitchforkSpeed(above), 1e-12);
  }
}

TEST(Stability, BisectRefusesABracketWithoutASignChange) {
  EXPECT_FALSE(bisect([](double x) { return x * x + 1; }, -1.0, 1.0, 1e-9));
  EXPECT_NEAR(*bisect([](double x) { return x - 0.3; }, 0.0, 1.0, 1e-12), 0.3, 1e-12);
}

}  // namespace
}  // namespace spp::analysis
