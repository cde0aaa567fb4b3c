#include "analysis/equilibrium_continuation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/analytic.h"
#include "analysis/stability.h"
#include "model/parameter_list.h"
#include "support/parameters.h"

// Continuation of straight motions and of the motionless state against the
// paper's closed forms: the Hopf lines g* (Eq. 48) and h_H, the pitchfork
// h_p (Eq. 70) with the speed v_pf (Eq. 71) on the branch it creates; at
// points the method was not tuned on, and with cases that must find nothing.
namespace spp::analysis {
namespace {

const model::ParameterInfo& parameter(std::string_view key) { return *model::findParameter(key); }

std::vector<SpecialPoint> ofType(const EquilibriumBranch& b, SpecialType type) {
  std::vector<SpecialPoint> out;
  for (const SpecialPoint& s : b.special) {
    if (s.type == type) out.push_back(s);
  }
  return out;
}

class GravityHopf : public testing::TestWithParam<std::pair<double, double>> {};

// Straight-falling from large g down to small g: it loses stability at g*.
TEST_P(GravityHopf, TheStraightFallingBranchHasItsHopfPointAtGStar) {
  const auto [gamma, kappa] = GetParam();
  const double gStar = hopfForceGravity(test::params(gamma, kappa));
  ASSERT_TRUE(std::isfinite(gStar) && gStar > 0.05);
  model::Parameters p = test::params(gamma, kappa, 2.0 * gStar + 0.5);
  const auto start = fallingState(model::FullModel(p));
  ASSERT_TRUE(start);
  const EquilibriumBranch b =
      continueEquilibrium(p, parameter("g"), *start, {.to = 0.05, .step = 0.02});
  EXPECT_NE(b.stop.find("reached"), std::string::npos) << b.stop;
  const auto hopf = ofType(b, SpecialType::kHopf);
  ASSERT_EQ(hopf.size(), 1u) << b.stop;
  EXPECT_NEAR(hopf[0].at.param, gStar, 1e-8);
  // Stable on one side of g* only: above it where gamma > kappa (Fig 1(b)),
  // below it where gamma < gamma_c (the foot of Fig 1(a)'s line).
  EXPECT_NE(b.points.front().stable, b.points.back().stable);
  EXPECT_EQ(b.points.front().stable, gamma > kappa);
  // Every point on the branch is an equilibrium falling straight down.
  for (const EquilibriumPoint& q : b.points) {
    model::Parameters at = p;
    at.g = q.param;
    EXPECT_LT(model::FullModel(at).coreDerivative(q.state).norm(), 1e-9);
    EXPECT_NEAR(q.state[0], 0.0, 1e-9);
    EXPECT_NEAR(-q.state[1], fallingSpeed(at), 1e-9);
  }
  EXPECT_TRUE(ofType(b, SpecialType::kFold).empty());
  EXPECT_TRUE(ofType(b, SpecialType::kBranchPoint).empty());
}

INSTANTIATE_TEST_SUITE_P(Lines, GravityHopf,
                         testing::Values(std::pair{0.1, 0.2}, std::pair{2.5, 0.75},
                                         std::pair{4.0, 0.75}, std::pair{1.1, 0.3}));

// Where eq (49) says there is no Hopf bifurcation (gamma below kappa), the
// branch stays stable to small g and finds none.
TEST(EquilibriumContinuation, NoHopfPointWhereTheClosedFormHasNone) {
  model::Parameters p = test::params(0.6, 0.75, 2.0);
  ASSERT_FALSE(std::isfinite(hopfForceGravity(p)));
  const auto start = fallingState(model::FullModel(p));
  ASSERT_TRUE(start);
  const EquilibriumBranch b =
      continueEquilibrium(p, parameter("g"), *start, {.to = 0.05, .step = 0.02});
  EXPECT_TRUE(b.special.empty());
  for (const EquilibriumPoint& q : b.points) EXPECT_TRUE(q.stable) << q.param;
}

// The straight motion along E under the electric-like force, from large h
// down: its Hopf point at h_H = |b| (gamma - gamma_c).
TEST(EquilibriumContinuation, TheElectricStraightBranchHasItsHopfPointAtHH) {
  for (const auto& [gamma, kappa] : {std::pair{4.0, 0.5}, std::pair{3.0, 0.5}}) {
    model::Parameters p = test::params(gamma, kappa, 0.0, 3.0);
    const double hH = hopfForceElectric(p);
    ASSERT_TRUE(std::isfinite(hH));
    const auto start = electricStraightState(model::FullModel(p));
    ASSERT_TRUE(start);
    const EquilibriumBranch b =
        continueEquilibrium(p, parameter("h"), *start, {.to = 0.05, .step = 0.02});
    const auto hopf = ofType(b, SpecialType::kHopf);
    ASSERT_GE(hopf.size(), 1u) << b.stop;
    EXPECT_NEAR(hopf[0].at.param, hH, 1e-8) << "gamma " << gamma;
  }
}

// The motionless state at gamma < 0 under the electric-like force: stable
// below h_p, a branch point at h_p from which the straight motions of speed
// v_pf grow; the motionless state has no Hopf point.
TEST(EquilibriumContinuation, TheMotionlessStateHasItsPitchforkAtHp) {
  for (const double gamma : {-0.5, -0.3}) {
    model::Parameters p = test::params(gamma, 0.5, 0.0, 0.1);
    const double hp = pitchforkForce(p);
    ASSERT_TRUE(std::isfinite(hp));
    const EquilibriumBranch b = continueEquilibrium(
        p, parameter("h"), motionlessState(model::FullModel(p)), {.to = hp + 0.5, .step = 0.02});
    const auto bp = ofType(b, SpecialType::kBranchPoint);
    ASSERT_EQ(bp.size(), 1u) << b.stop;
    EXPECT_NEAR(bp[0].at.param, hp, 1e-8);
    EXPECT_TRUE(ofType(b, SpecialType::kHopf).empty());
    EXPECT_TRUE(b.points.front().stable);
    EXPECT_FALSE(b.points.back().stable);
    for (const EquilibriumPoint& q : b.points) EXPECT_LT(q.state.head<2>().norm(), 1e-12);
  }
}

// Switched onto at h_p, the other branch: straight motions (v != 0) on the
// far side of h_p only, with the speed v_pf of Eq. 71, equilibria of the
// equations; stable, as the motionless state is not there (the pitchfork is
// supercritical). Asked to go below h_p it turns at h_p onto its mirror
// image, -v, and comes back.
TEST(EquilibriumContinuation, TheBranchSwitchedOntoAtHpIsTheStraightMotionOfSpeedVpf) {
  for (const double gamma : {-0.5, -0.3}) {
    model::Parameters p = test::params(gamma, 0.5, 0.0, 0.1);
    const double hp = pitchforkForce(p);
    const EquilibriumBranch motionless = continueEquilibrium(
        p, parameter("h"), motionlessState(model::FullModel(p)), {.to = hp + 0.5, .step = 0.02});
    const auto bp = ofType(motionless, SpecialType::kBranchPoint);
    ASSERT_EQ(bp.size(), 1u) << motionless.stop;
    for (const double to : {hp + 0.5, hp - 0.5}) {
      const EquilibriumBranch b =
          continueFromBranchPoint(p, parameter("h"), bp[0].at.state, bp[0].at.param, {.to = to});
      ASSERT_GE(b.points.size(), 10u) << b.stop;
      EXPECT_TRUE(b.special.empty() || to < hp) << b.stop;
      double closest = INFINITY;
      for (const EquilibriumPoint& q : b.points) {
        model::Parameters at = p;
        at.h = q.param;
        EXPECT_GT(q.param, hp) << "gamma " << gamma;
        EXPECT_LT(model::FullModel(at).coreDerivative(q.state).norm(), 1e-10);
        EXPECT_GT(q.state.head<2>().norm(), 1e-3);
        EXPECT_NEAR(q.state.head<2>().norm(), pitchforkSpeed(at), 1e-9) << q.param;
        EXPECT_TRUE(q.stable) << q.param;
        closest = std::min(closest, q.param - hp);
      }
      EXPECT_LT(closest, 1e-3) << "starts at h_p";
      if (to > hp) {
        EXPECT_NEAR(b.points.back().param, to, 1e-12) << b.stop;
      } else {
        EXPECT_EQ(b.stop.find("reached"), std::string::npos) << b.stop;
      }
    }
  }
}

TEST(EquilibriumContinuation, AFreeStraightMotionIsNotIsolated) {
  const model::Parameters p = test::params(0.5, 0.5);
  const double v = freeStraightSpeed(p);
  model::FullModel::Core c;
  c << v, 0.0, 0.5 * p.b * v * v / p.kappa, 0.0;
  EXPECT_THROW(continueEquilibrium(p, parameter("gamma"), c, {.to = 1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace spp::analysis
