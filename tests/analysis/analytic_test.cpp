#include "analysis/analytic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/angles.h"
#include "model/full_model.h"
#include "model/polar_view.h"
#include "support/parameters.h"
#include "support/tolerances.h"
#include "support/trajectory.h"

namespace spp::analysis {
namespace {

using model::FullModel;
using model::kPi;

using test::params;

// The attractor reached from a generic state (not on a symmetry axis).
struct Attractor {
  FullModel::State y;
  model::PolarState polar;
  double omega;  // dphi/dt
};
Attractor settle(const model::Parameters& p, double tEnd) {
  FullModel::State y0;
  y0 << 0.0, 0.0, 0.31, 0.12, 0.05, -0.02;
  const FullModel m(p);
  Attractor a;
  a.y = test::dopri5To(m, y0, tEnd, 1e-12, 1e-14);
  model::PolarView view;
  a.polar =
      view(a.y[FullModel::kV1], a.y[FullModel::kV2], a.y[FullModel::kS11], a.y[FullModel::kS12]);
  FullModel::State d;
  m.derivative(a.y, d);
  const double v1 = a.y[FullModel::kV1], v2 = a.y[FullModel::kV2];
  a.omega = (v1 * d[FullModel::kV2] - v2 * d[FullModel::kV1]) / (v1 * v1 + v2 * v2);
  return a;
}

// psi is defined modulo pi; the distance between two values of it.
double psiDistance(double a, double b) { return std::abs(std::remainder(a - b, kPi)); }

TEST(Analytic, ThresholdsOfThePaper) {
  // Section 3: gamma_c = 0.18 for kappa = 0.2 and 1.5 for kappa = 0.75; B = 1.25 and 1/3.
  EXPECT_NEAR(gammaC(params(0, 0.2)), 0.18, test::kRoundOff);
  EXPECT_NEAR(gammaC(params(0, 0.75)), 1.5, test::kRoundOff);
  EXPECT_NEAR(model::couplingB(params(0, 0.2)), 1.25, test::kRoundOff);
  EXPECT_NEAR(model::couplingB(params(0, 0.75)), 1.0 / 3.0, test::kRoundOff);
  // Section 5: B = 0.5 for kappa = 0.5; both forms of eq (1.7) agree.
  const model::Parameters p = params(0, 0.5);
  const double bb = model::couplingB(p);
  EXPECT_NEAR(bb, 0.5, test::kRoundOff);
  EXPECT_NEAR(gammaC(p), p.kappa * (1 + bb) / (2 * bb), test::kRoundOff);
  EXPECT_NEAR(hopfForceElectric(params(3.0, 0.5)), 0.5 * (3.0 - 0.75), test::kRoundOff);
  EXPECT_NEAR(elongationFlipForce(params(3.0, 0.5)), 1.5, test::kRoundOff);
  EXPECT_NEAR(pitchforkForce(params(-0.5, 0.5)), 0.5, test::kRoundOff);
  EXPECT_TRUE(std::isnan(pitchforkForce(params(0.5, 0.5))));
  EXPECT_TRUE(std::isnan(hopfForceElectric(params(0.5, 0.5))));
  // Eq (N1.6): no Hopf line for kappa = 0.75 below gamma_c (B < 1).
  EXPECT_TRUE(std::isnan(hopfForceGravity(params(1.0, 0.75))));
}

TEST(Analytic, FreeStraightMotionIsReached) {
  for (double gamma : {0.2, 0.5}) {  // 0 < gamma < gamma_c = 0.75
    const model::Parameters p = params(gamma, 0.5);
    const Attractor a = settle(p, 3000.0);
    const double v = freeStraightSpeed(p);
    EXPECT_NEAR(a.polar.v, v, test::kAnalytic);
    // ds/dt = 0 with cos 2psi = -1: s = |b| v^2 / kappa, n perpendicular to v (b < 0).
    EXPECT_NEAR(a.polar.s, std::abs(p.b) * v * v / p.kappa, test::kAnalytic);
    EXPECT_NEAR(psiDistance(a.polar.psi, kPi / 2), 0.0, test::kAnalytic);
    EXPECT_NEAR(a.omega, 0.0, test::kAnalytic);
  }
}

TEST(Analytic, FreeCircularMotionIsReached) {
  for (auto [gamma, kappa] : {std::pair{3.0, 0.5}, std::pair{1.0, 0.2}, std::pair{2.0, 0.75}}) {
    const model::Parameters p = params(gamma, kappa);
    const std::optional<CircularMotion> c = freeCircularMotion(p);
    ASSERT_TRUE(c) << "gamma = " << gamma << " > gamma_c";
    const Attractor a = settle(p, 2000.0);
    EXPECT_NEAR(a.polar.v, c->v, test::kAnalytic);
    EXPECT_NEAR(a.polar.s, c->s, test::kAnalytic);
    // The orbit turns one way or the other: psi or pi - psi.
    EXPECT_NEAR(std::min(psiDistance(a.polar.psi, c->psi), psiDistance(a.polar.psi, kPi - c->psi)),
                0.0, test::kAnalytic);
    EXPECT_NEAR(std::abs(a.omega), c->omega0, test::kAnalytic);
  }
  EXPECT_FALSE(freeCircularMotion(params(0.5, 0.5)));
}

TEST(Analytic, StraightFallingSpeedIsTheRootOfTheCubic) {
  // kappa = 0.75, gamma = 2, g above g* = 0.685: the straight-falling motion is stable.
  for (double g : {1.0, 2.0}) {
    const model::Parameters p = params(2.0, 0.75, g);
    const double v = fallingSpeed(p);
    const double bb = model::couplingB(p);
    EXPECT_NEAR((1 + bb) * v * v * v - p.gamma * v - p.g, 0.0, 1e-13);
    const Attractor a = settle(p, 2000.0);
    EXPECT_NEAR(a.polar.v, v, test::kAnalytic) << "g = " << g;
    EXPECT_NEAR(a.polar.phi, 3 * kPi / 2, test::kAnalytic) << "falls along -y";
    EXPECT_NEAR(psiDistance(a.polar.psi, kPi / 2), 0.0, test::kAnalytic) << "n perpendicular to g";
  }
  // gamma < 0: motionless without force, falling with it.
  const model::Parameters p = params(-0.5, 0.2, 0.3);
  EXPECT_NEAR(settle(p, 2000.0).polar.v, fallingSpeed(p), test::kAnalytic);
}

TEST(Analytic, PitchforkSpeedUnderTheElectricForce) {
  // gamma = -0.5, kappa = 0.5: h_p = 0.5. Above it the particle moves along E at
  // v_pf (eq 3-2.20); below it stays motionless.
  const double hp = pitchforkForce(params(-0.5, 0.5));
  for (double h : {0.55, 0.6, 0.8}) {
    const model::Parameters p = params(-0.5, 0.5, 0.0, h);
    const Attractor a = settle(p, 4000.0);
    EXPECT_NEAR(a.polar.v, pitchforkSpeed(p), test::kAnalytic) << "h = " << h;
    EXPECT_NEAR(std::abs(std::sin(a.polar.phi)), 0.0, test::kAnalytic) << "moves along E";
  }
  const Attractor still = settle(params(-0.5, 0.5, 0.0, 0.9 * hp), 4000.0);
  EXPECT_LT(still.polar.v, 1e-9);
  EXPECT_TRUE(std::isnan(pitchforkSpeed(params(-0.5, 0.5, 0.0, 0.4))));
}

}  // namespace
}  // namespace spp::analysis
