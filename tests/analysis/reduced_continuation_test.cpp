#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/analytic.h"
#include "analysis/equilibrium_continuation.h"
#include "analysis/orbit_continuation.h"
#include "integrate/rk4.h"
#include "model/parameter_list.h"
#include "model/reduced_model.h"
#include "support/parameters.h"

// Continuation of the reduced two-variable (phi, psi) equations: their
// straight-falling fixed point's Hopf point against the paper's trace
// condition, and the circular-drift orbit's approach to the saddle
// homoclinic orbit against the bisection of src/pipeline/reduced_lines.cpp.
namespace spp::analysis {
namespace {

TEST(ReducedContinuation, TheStraightFallingHopfPointIsWhereThePapersTraceVanishes) {
  // gamma = 2.5, kappa = 0.75: a plane point not used elsewhere. The fixed
  // point (3 pi / 2, pi / 2) loses stability where tr L of eq (3-1.17),
  // -g / v - kappa + 2 B v^2, is 0 with (1 + B) v^3 - gamma v - g = 0: the
  // same g* as eq (N1.5) of the full equations.
  const model::Parameters base = test::params(2.5, 0.75, 2.5);  // g* = 1.62
  const model::ParameterInfo& g = *model::findParameter("g");
  const EquilibriumBranch b =
      continueReducedEquilibrium(base, g, Eigen::Vector2d(1.5 * M_PI, 0.5 * M_PI), {.to = 0.5});
  const double gStar = hopfForceGravity(base);
  ASSERT_TRUE(std::isfinite(gStar));
  int hopfs = 0;
  for (const SpecialPoint& s : b.special) {
    if (s.type != SpecialType::kHopf) continue;
    ++hopfs;
    EXPECT_NEAR(s.at.param, gStar, 1e-8);
    EXPECT_NEAR(s.at.state[0], 1.5 * M_PI, 1e-8);
    EXPECT_NEAR(s.at.state[1], 0.5 * M_PI, 1e-8);
    // The trace from the paper's closed form, at the speed of eq (N1.3).
    model::Parameters at = base;
    at.g = s.at.param;
    const double v = fallingSpeed(at);
    const double trace = -at.g / v - at.kappa + 2.0 * model::couplingB(at) * v * v;
    EXPECT_NEAR(trace, 0.0, 1e-7);
    EXPECT_NEAR(s.at.eigenvalues.sum().real(), trace, 1e-7);
    // det L = g kappa / v, eq (3-1.18): the pair's frequency.
    EXPECT_NEAR(std::abs(s.at.eigenvalues[0].imag()), std::sqrt(at.g * at.kappa / v), 1e-6);
    EXPECT_NEAR(s.at.speed, v, 1e-9);
  }
  EXPECT_EQ(hopfs, 1) << b.stop;
  // Stable above g*, unstable below, as the paper says.
  EXPECT_TRUE(b.points.front().stable);
  EXPECT_FALSE(b.points.back().stable);
}

TEST(ReducedContinuation, TheElectricStraightMotionsHopfPointIsHH) {
  // Eq (3-2.10): the straight motion (0, psi0) loses stability at
  // h_H = |b| (gamma - gamma_c). gamma = 2, kappa = 0.5: gamma_c = 0.75,
  // h_H = 0.625, below h* = |b| gamma = 1 where n turns parallel to v.
  const model::Parameters base = test::params(2.0, 0.5, 0.0, 0.9);
  const model::ParameterInfo& h = *model::findParameter("h");
  const double hH = hopfForceElectric(base);
  ASSERT_TRUE(std::isfinite(hH));
  // The straight motion along E: psi0 from a fixed point of (F, G) near pi/2.
  const EquilibriumBranch b =
      continueReducedEquilibrium(base, h, Eigen::Vector2d(0.0, 0.5 * M_PI), {.to = 0.1});
  int hopfs = 0;
  for (const SpecialPoint& s : b.special) {
    if (s.type != SpecialType::kHopf) continue;
    ++hopfs;
    EXPECT_NEAR(s.at.param, hH, 1e-8);
  }
  EXPECT_EQ(hopfs, 1) << b.stop;
}

// A state on the reduced attractor from (phi, psi) and the time phi takes
// to gain 2 pi there: the circular-drift orbit's period.
struct Start {
  Eigen::Vector2d state;
  double period;
};
Start circularDrift(const model::Parameters& p, double phi, double psi) {
  struct Flow {
    using State = Eigen::Vector2d;
    model::ReducedModel m;
    void derivative(const State& y, State& d) const { d = m.flow(y[0], y[1]); }
  } flow{model::ReducedModel(p)};
  Eigen::Vector2d y(phi, psi), f, next;
  const double dt = 0.005;
  for (int k = 0; k < 200000; ++k) {
    flow.derivative(y, f);
    integrate::rk4Step(flow, y, f, dt, next);
    y = next;
  }
  const Eigen::Vector2d start = y;
  double t = 0.0;
  while (std::abs(y[0] - start[0]) < 2.0 * M_PI && t < 1000.0) {
    flow.derivative(y, f);
    integrate::rk4Step(flow, y, f, dt, next);
    y = next;
    t += dt;
  }
  return {start, t};
}

TEST(ReducedContinuation, TheCircularDriftOrbitEndsAtTheSaddleHomoclinicPoint) {
  // gamma = 3, kappa = 0.75 under gravity: scenes/paper/fig10c and fig10d
  // sit either side of the bisection's g_h = 0.2451328 (circular-drift at
  // 0.245132, not at 0.245133).
  const model::Parameters base = test::params(3.0, 0.75, 0.24);
  const Start s = circularDrift(base, 1.0, 0.5);
  const OrbitBranch b = continueReducedOrbit(base, *model::findParameter("g"), s.state, s.period,
                                             {.to = 0.25, .step = 0.01, .maxStep = 0.5});
  ASSERT_FALSE(b.points.empty());
  const OrbitPoint& first = b.points.front();
  EXPECT_EQ(first.motion.motion, Motion::kCircularDrift) << first.motion.reason;
  EXPECT_EQ(std::abs(first.winding[0]), 1);
  EXPECT_TRUE(first.stable);
  ASSERT_FALSE(b.special.empty()) << b.stop;
  const OrbitSpecialPoint& end = b.special.back();
  ASSERT_EQ(end.type, OrbitSpecialType::kHomoclinic) << b.stop;
  EXPECT_GT(end.at.param, 0.245132);
  EXPECT_LT(end.at.param, 0.245133);
  EXPECT_NEAR(end.at.param, 0.2451328, 1e-7);
  RecordProperty("homoclinic_g", std::to_string(end.at.param));
  std::printf("homoclinic end g_h = %.12g, period %.6g, %zu orbits\n", end.at.param, end.at.period,
              b.points.size());
  // The period rose on the approach, as -ln(g_h - g) / lambda.
  EXPECT_GT(end.at.period, first.period + 10.0);
}

// At kappa = 0.2, gamma = 3 the circular-drift orbit's branch also stalls
// with its tangent along the period (near g = 1.40132, where the
// saddle-homoclinic line of Fig 1(a) is bisected), but no saddle is near its
// orbits (the reduced equations have none there: the only fixed point moves
// down, unstable), and its period stays near 19.6: not a homoclinic end,
// and not named one.
TEST(ReducedContinuation, ABranchThatStallsWithNoSaddleNearIsNoHomoclinicEnd) {
  const model::Parameters base = test::params(3.0, 0.2, 1.4013);
  const Start s = circularDrift(base, 0.0, 1.2);
  const OrbitBranch b = continueReducedOrbit(base, *model::findParameter("g"), s.state, s.period,
                                             {.to = 1.6, .step = 0.01, .maxStep = 0.5});
  ASSERT_FALSE(b.points.empty());
  EXPECT_EQ(b.points.front().motion.motion, Motion::kCircularDrift);
  EXPECT_TRUE(b.special.empty()) << b.stop;
  EXPECT_NE(b.stop.find("no saddle near the orbit"), std::string::npos) << b.stop;
  EXPECT_GT(b.points.back().param, 1.40132);
  EXPECT_LT(b.points.back().param, 1.40133);
  EXPECT_LT(b.points.back().period, 20.0);
}

}  // namespace
}  // namespace spp::analysis
