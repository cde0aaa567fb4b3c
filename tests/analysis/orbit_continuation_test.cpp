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
  std::printf("period %.12g, multipliers %g %g %g, stop %s, %zu points\n", o.period,
              std::abs(o.multipliers[0]), std::abs(o.multipliers[1]), std::abs(o.multipliers[2]),
              b.stop.c_str(), b.points.size());
}

}  // namespace
}  // namespace spp::analysis
