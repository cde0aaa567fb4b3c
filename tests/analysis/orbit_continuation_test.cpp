#include "analysis/orbit_continuation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analytic.h"
#include "analysis/equilibrium_continuation.h"
#include "analysis/stability.h"
#include "model/parameter_list.h"
#include "simulation/run.h"
#include "support/direct_flow.h"
#include "support/parameters.h"

// Continuation of periodic orbits by shooting, against direct simulation:
// the orbit's period and stability, and where a branch's stability changes.
namespace spp::analysis {
namespace {

// The attractor of a full-model run from (v, S): its period and a state on it.
struct Attractor {
  model::FullModel::Core state;
  double period;
};
Attractor attractorOf(const model::Parameters& p, double vx, double vy) {
  return {test::settled(p, vx, vy, 0.1, 2000.0), 0.0};
}

TEST(OrbitContinuation, TheZigzag1OrbitsPeriodAndStabilityAgreeWithSimulation) {
  // Zigzag-1 under gravity, scenes/gravity/zigzag1.toml.
  const model::Parameters p = test::params(3.0, 0.2, 1.2);
  Attractor a = attractorOf(p, 0.5, 0.1);
  a.period = 8.4;  // a rough guess; shooting finds the period
  const OrbitBranch b = continueOrbit(p, *model::findParameter("g"), a.state, a.period,
                                      {.to = 1.3, .step = 0.01});
  ASSERT_GE(b.points.size(), 2u) << b.stop;
  const OrbitPoint& o = b.points.front();
  EXPECT_TRUE(o.stable);
  EXPECT_EQ(o.motion.motion, Motion::kZigzag1) << o.motion.reason;
  EXPECT_NEAR(std::abs(o.trivial), 1.0, 1e-7);
  // The period against a direct run: the orbit's state returns to itself
  // after T, and not after T +- 1e-3.
  auto distanceAfter = [&](double t) {
    simulation::RunSpec run;
    run.parameters = p;
    run.initial.v = {o.state[0], o.state[1]};
    run.initial.S = {o.state[2], o.state[3]};
    run.integrator.rtol = 1e-12;
    run.integrator.atol = 1e-14;
    run.time.transient = t;
    run.time.duration = 0.0;
    model::FullModel::Core end;
    simulation::RunCallbacks callbacks;
    callbacks.onSample = [&](const simulation::Sample& s) { end << s.v1, s.v2, s.s11, s.s12; };
    simulation::run(run, 1.0, callbacks);
    return (end - o.state).norm();
  };
  EXPECT_LT(distanceAfter(o.period), 1e-7);
  EXPECT_GT(distanceAfter(o.period + 1e-3), 1e-4);
  EXPECT_GT(distanceAfter(o.period - 1e-3), 1e-4);
}

// Followed down in g, zigzag-1 loses stability where a complex pair of
// multipliers leaves the unit circle (docs/continuation.md quotes the point
// to five digits), stable above it and unstable below.
TEST(OrbitContinuation, TheZigzag1BranchHasATorusPointAtG062833) {
  const model::Parameters p = test::params(3.0, 0.2, 1.2);
  const Attractor a = attractorOf(p, 0.5, 0.1);
  const OrbitBranch b =
      continueOrbit(p, *model::findParameter("g"), a.state, 8.4, {.to = 0.5, .step = 0.01});
  ASSERT_EQ(b.special.size(), 1u) << b.stop;
  const OrbitSpecialPoint& torus = b.special[0];
  EXPECT_EQ(torus.type, OrbitSpecialType::kTorus);
  EXPECT_NEAR(torus.at.param, 0.62833, 5e-6);
  EXPECT_NEAR(torus.at.largestMultiplier(), 1.0, 1e-6);
  for (const OrbitPoint& q : b.points) {
    if (std::abs(q.param - torus.at.param) < 1e-3) continue;
    EXPECT_EQ(q.stable, q.param > torus.at.param) << q.param;
    EXPECT_EQ(q.motion.motion, Motion::kZigzag1) << q.param << " " << q.motion.reason;
  }
}

// The largest |v1| over one period from `state`: the zigzag's sideways
// swing, 0 on the straight fall (gravity along -y).
double sidewaysSwing(const model::Parameters& p, const model::FullModel::Core& state,
                     double period) {
  simulation::RunSpec run;
  run.parameters = p;
  run.initial.v = {state[0], state[1]};
  run.initial.S = {state[2], state[3]};
  run.integrator.rtol = 1e-11;
  run.integrator.atol = 1e-13;
  run.time.transient = 0.0;
  run.time.duration = period;
  double most = 0.0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) { most = std::max(most, std::abs(s.v1)); };
  simulation::run(run, period / 400.0, callbacks);
  return most;
}

// The orbit born at the straight fall's Hopf point g* (gamma = 2, kappa =
// 0.75): by the Hopf normal form its size a goes as sqrt|g - g*| and its
// period as 2 pi / omega_H + O(a^2), so that halving a quarters both the
// distance to g* and the period's excess; the next terms are O(a^4), a
// relative correction of order a^2 (measured: the ratios are 4 and 2 to
// 1e-3 at a = 0.04): to 1 per cent here.
TEST(OrbitContinuation, TheOrbitBornAtTheHopfPointShrinksOntoItWithPeriod2PiOverOmega) {
  const model::Parameters base = test::params(2.0, 0.75, 1.0);
  const model::ParameterInfo& g = *model::findParameter("g");
  const double gStar = hopfForceGravity(base);
  const EquilibriumBranch falling =
      continueEquilibrium(base, g, *fallingState(model::FullModel(base)), {.to = 0.5});
  ASSERT_EQ(falling.special.size(), 1u) << falling.stop;
  const EquilibriumPoint& hopf = falling.special[0].at;
  ASSERT_NEAR(hopf.param, gStar, 1e-9);
  const double periodH = 2.0 * M_PI / hopf.eigenvalues.imag().cwiseAbs().maxCoeff();

  const double sizes[] = {0.04, 0.02, 0.01};
  double distance[3], excess[3], swing[3];
  for (int i = 0; i < 3; ++i) {
    const OrbitGuess o = orbitNearHopf(base, g, hopf.state, hopf.param, sizes[i]);
    model::Parameters at = base;
    at.g = o.param;
    distance[i] = gStar - o.param;
    excess[i] = o.period - periodH;
    swing[i] = sidewaysSwing(at, o.state, o.period);
    // Born below g*, where the straight fall is unstable (supercritical).
    EXPECT_GT(distance[i], 0.0) << sizes[i];
    EXPECT_GT(swing[i], 0.1 * sizes[i]) << "collapsed onto the equilibrium";
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(distance[i] / distance[i + 1], 4.0, 0.04) << sizes[i];
    EXPECT_NEAR(excess[i] / excess[i + 1], 4.0, 0.04) << sizes[i];
    // The swing, measured by direct simulation, halves with the size held.
    EXPECT_NEAR(swing[i] / swing[i + 1], 2.0, 0.02) << sizes[i];
  }
  // At the smallest: g* and 2 pi / omega_H to the O(a^2) left.
  EXPECT_LT(distance[2], 1e-3);
  EXPECT_LT(std::abs(excess[2]), 0.05);
  // Followed from there, the branch is the zigzag-1 orbit, stable.
  model::Parameters at = base;
  const OrbitGuess o = orbitNearHopf(base, g, hopf.state, hopf.param, 0.01);
  at.g = o.param;
  const OrbitBranch b = continueOrbit(at, g, o.state, o.period, {.to = gStar - 0.05});
  ASSERT_GE(b.points.size(), 3u) << b.stop;
  EXPECT_NE(b.stop.find("reached"), std::string::npos) << b.stop;
  EXPECT_TRUE(b.points.back().stable);
  EXPECT_EQ(b.points.back().motion.motion, Motion::kZigzag1) << b.points.back().motion.reason;
}

}  // namespace
}  // namespace spp::analysis
