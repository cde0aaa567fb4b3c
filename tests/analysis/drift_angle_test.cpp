#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/motion_classifier.h"
#include "integrate/dopri5.h"
#include "integrate/sample_clock.h"
#include "model/forces.h"
#include "model/full_model.h"
#include "model/polar_view.h"
#include "support/parameters.h"

// The drift angle eta of circular-drift motion is measured in the force's own
// frame: from the axis across the force, positive against it, folded by the
// mirror through the force's line. So it is a property of the orbit, not of
// the axis the force happens to point along, and mirror images agree.
namespace spp::analysis {
namespace {

using model::FullModel;

// Circular drift at gamma = 3, kappa = 0.2, g = 0.7 (scenes/gravity/circular_drift.toml).
model::Parameters circularDriftParameters() { return test::params(3.0, 0.2, 0.7); }

// A constant force along +x, defined here only: gravity's (0, -1) turned by
// +90 degrees. Its strength sits in Parameters::g, which the runs below give
// only to the force named.
constexpr model::ForceField kForceAlongX{
    .strength = {.key = "w",
                 .symbol = "w",
                 .member = &model::Parameters::g,
                 .range = model::kCoefficientRange,
                 .doc = "a test's force along x."},
    .name = "force along x",
    .fieldSymbol = "w",
    .force = {1.0, 0.0},
    .tensor = {0.0, 0.0},
    .straightMotion = "straight",
};

// The attractor over [1000, 1100], sampled every 0.01 as spp classifies it.
std::vector<TrajectorySample> attractor(const FullModel& m, const FullModel::State& y0) {
  struct Sink {
    std::vector<TrajectorySample> out;
    model::PolarView polar;
    void sample(double t, const FullModel::State& y) {
      const model::PolarState q = polar(y[FullModel::kV1], y[FullModel::kV2],
                                        y[FullModel::kS11], y[FullModel::kS12]);
      out.push_back({t, y[FullModel::kX], y[FullModel::kY], q.v, q.phi, q.psi, q.s});
    }
    void stepped(double) {}
  } sink;
  const integrate::Dopri5Settings settings{.rtol = 1e-10, .atol = 1e-12};
  integrate::integrateDopri5(m, y0, 0.0, settings, integrate::SampleClock(1000.0, 0.01, 1100.0),
                             sink);
  return sink.out;
}

FullModel::State state(double vx, double vy, double s11, double s12) {
  FullModel::State y = FullModel::State::Zero();
  y[FullModel::kV1] = vx;
  y[FullModel::kV2] = vy;
  y[FullModel::kS11] = s11;
  y[FullModel::kS12] = s12;
  return y;
}

TEST(DriftAngle, AnOrbitAndItsMirrorImageGiveOneEta) {
  const model::Parameters p = circularDriftParameters();
  const FullModel m(p);
  // The mirror x -> -x through gravity's line: v1 -> -v1, S12 -> -S12.
  const Classification right = classifyTrajectory(attractor(m, state(-0.5, 0.1, 0.1, 0.0)), p);
  const Classification left = classifyTrajectory(attractor(m, state(0.5, 0.1, 0.1, -0.0)), p);
  ASSERT_EQ(right.motion, Motion::kCircularDrift) << right.reason;
  ASSERT_EQ(left.motion, Motion::kCircularDrift) << left.reason;
  ASSERT_TRUE(right.eta && left.eta);
  EXPECT_NEAR(*right.eta, *left.eta, 1e-6);
  // Fig 5: the drift runs down and to the side at this g, within (-pi/2, 0).
  EXPECT_LT(*right.eta, 0.0);
  EXPECT_GT(*right.eta, -0.5 * M_PI);
}

TEST(DriftAngle, TheSameOrbitUnderAForceAlongXGivesGravitysEta) {
  const model::Parameters p = circularDriftParameters();
  const Classification underGravity =
      classifyTrajectory(attractor(FullModel(p), state(-0.5, 0.1, 0.1, 0.0)), p);

  // Everything turned by +90 degrees: v -> (-v2, v1); S, a tensor, turns by
  // twice the angle, (S11, S12) -> (-S11, -S12).
  const model::ForceField* alongX[] = {&kForceAlongX};
  const model::ForceTerms turned = model::forceTerms(p, alongX);
  ASSERT_EQ(turned.force[0], 0.7);
  ASSERT_EQ(turned.force[1], 0.0);
  const std::vector<TrajectorySample> samples =
      attractor(FullModel(p, turned), state(-0.1, -0.5, -0.1, -0.0));
  const Classification underX = classifyTrajectory(samples, p, turned);
  ASSERT_EQ(underX.motion, Motion::kCircularDrift) << underX.reason;
  ASSERT_TRUE(underGravity.eta && underX.eta);
  EXPECT_NEAR(*underX.eta, *underGravity.eta, 1e-6);

  // Its mirror image through the force's line, y -> -y: v2 -> -v2, S12 -> -S12.
  const Classification mirrored = classifyTrajectory(
      attractor(FullModel(p, turned), state(-0.1, 0.5, -0.1, 0.0)), p, turned);
  ASSERT_EQ(mirrored.motion, Motion::kCircularDrift) << mirrored.reason;
  ASSERT_TRUE(mirrored.eta);
  EXPECT_NEAR(*mirrored.eta, *underGravity.eta, 1e-6);

  // Measured in the paper's frame instead, as if the force pointed along -y,
  // the same samples give another angle: the frame is what makes them agree.
  const Classification wrongFrame = classifyTrajectory(samples, p);
  ASSERT_TRUE(wrongFrame.eta);
  EXPECT_GT(std::abs(*wrongFrame.eta - *underGravity.eta), 0.5)
      << "gravity " << *underGravity.eta << ", along x " << *underX.eta << ", in the paper's frame "
      << *wrongFrame.eta;
}

}  // namespace
}  // namespace spp::analysis
