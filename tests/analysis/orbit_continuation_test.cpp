#include "analysis/orbit_continuation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/parameter_list.h"
#include "simulation/run.h"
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
  simulation::RunSpec run;
  run.parameters = p;
  run.initial.v = {vx, vy};
  run.initial.S = {0.1, 0.0};
  run.time.transient = 2000.0;
  run.time.duration = 0.0;
  simulation::RunCallbacks callbacks;
  Attractor a{};
  callbacks.onSample = [&](const simulation::Sample& s) { a.state << s.v1, s.v2, s.s11, s.s12; };
  simulation::run(run, 1.0, callbacks);
  return a;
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

}  // namespace
}  // namespace spp::analysis
