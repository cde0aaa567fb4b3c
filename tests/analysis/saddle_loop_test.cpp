#include "analysis/saddle_loop.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/phase_fixed_points.h"
#include "model/angles.h"
#include "model/reduced_model.h"
#include "support/parameters.h"

namespace spp::analysis {
namespace {

model::Parameters gravity(double gamma, double kappa, double g) {
  return test::params(gamma, kappa, g);
}

// The saddle of the reduced equations under the gravity-like force that
// the circular-drift orbit's loop passes: moving up, (pi/2, pi/2).
const Eigen::Vector2d kUpward{model::kPi / 2.0, model::kPi / 2.0};

// How many times phi turns over 500 time units from 1e-8 along the
// saddle's unstable eigenvector, the branch that leaves with phi
// increasing: RK4 at 0.002, nothing of saddle_loop.cpp. Below the loop it
// winds onto the circular-drift orbit; above it swings back into zigzag-1.
double unstableManifoldTurns(const model::Parameters& p) {
  const model::ReducedModel m(p);
  Eigen::Vector2d x = kUpward;
  for (int k = 0; k < 40; ++k) {
    const Eigen::Matrix2d j = stabilityMatrix(m, x[0], x[1]);
    x -= j.partialPivLu().solve(m.flow(x[0], x[1]));
  }
  const Eigen::EigenSolver<Eigen::Matrix2d> es(stabilityMatrix(m, x[0], x[1]));
  const int u = es.eigenvalues()[0].real() > 0.0 ? 0 : 1;
  Eigen::Vector2d e = es.eigenvectors().col(u).real().normalized();
  if (e[0] < 0.0) e = -e;
  const double phi0 = x[0];
  x += 1e-8 * e;
  auto f = [&](const Eigen::Vector2d& y) { return m.flow(y[0], y[1]); };
  const double dt = 0.002;
  for (int n = 0; n < 250000; ++n) {
    const Eigen::Vector2d k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                          k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return (x[0] - phi0) / model::kTwoPi;
}

// Fig 10: the loop at gamma = 3, kappa = 0.75 lies between g = 0.245132
// (circular-drift, Fig 10(c)) and 0.245133 (zigzag-1, Fig 10(d)); its zero
// agrees with one-parameter continuation's homoclinic end, where the
// circular-drift orbit's period grows without bound (0.245132834736,
// reduced_continuation_test), a different method.
TEST(SaddleLoop, TheCircularDriftsHomoclinicOrbitOfFig10) {
  SaddleLoop loop{.saddle = kUpward, .winding = 1};
  const auto zero =
      saddleLoopZero(gravity(3.0, 0.75, 0.0), &model::Parameters::g, 0.24, 1e-3, loop, 1e-12);
  ASSERT_TRUE(zero);
  EXPECT_GT(*zero, 0.245132);
  EXPECT_LT(*zero, 0.245133);
  EXPECT_NEAR(*zero, 0.245132834736, 1e-9);
  EXPECT_NEAR(loop.saddle[0], model::kPi / 2.0, 1e-9);
}

// Where no value was tuned on (gamma = 1.7, kappa = 0.75, g near 0.017):
// the zero sits where the unstable manifold, integrated alone, stops
// winding (more than 3 turns in 500, against under 1.5), 3e-7 either side
// of it; the classifying bisection of the lines
// put it 1.25e-6 higher (0.0169895), where the manifold no longer winds.
TEST(SaddleLoop, ItsZeroIsWhereTheUnstableManifoldStopsWinding) {
  SaddleLoop loop{.saddle = kUpward, .winding = 1};
  const auto zero =
      saddleLoopZero(gravity(1.7, 0.75, 0.0), &model::Parameters::g, 0.0169, 1e-4, loop, 1e-12);
  ASSERT_TRUE(zero);
  EXPECT_GT(unstableManifoldTurns(gravity(1.7, 0.75, *zero - 3e-7)), 3.0);
  EXPECT_LT(unstableManifoldTurns(gravity(1.7, 0.75, *zero + 3e-7)), 1.5);
  EXPECT_LT(unstableManifoldTurns(gravity(1.7, 0.75, 0.0169895)), 1.5);
}

// The split's sign: negative below the loop, where the manifold passes the
// saddle's image and winds on, positive above, 1 far above where it swings
// back before the section; the mirror image (phi -> pi - phi, turning the
// other way) has the same loop. Not tuned on: gamma = 2.5.
TEST(SaddleLoop, SplitsSignSaysWhichWayTheManifoldGoes) {
  SaddleLoop up{.saddle = kUpward, .winding = 1};
  const auto zero =
      saddleLoopZero(gravity(2.5, 0.75, 0.0), &model::Parameters::g, 0.13, 1e-3, up, 1e-12);
  ASSERT_TRUE(zero);
  for (const int winding : {1, -1}) {
    SaddleLoop loop{.saddle = kUpward, .winding = winding};
    const auto below = saddleLoopSplit(model::ReducedModel(gravity(2.5, 0.75, *zero - 1e-6)), loop);
    const auto above = saddleLoopSplit(model::ReducedModel(gravity(2.5, 0.75, *zero + 1e-6)), loop);
    const auto far = saddleLoopSplit(model::ReducedModel(gravity(2.5, 0.75, *zero + 0.05)), loop);
    ASSERT_TRUE(below && above && far) << winding;
    EXPECT_LT(*below, 0.0) << winding;
    EXPECT_GT(*above, 0.0) << winding;
    EXPECT_EQ(*far, 1.0) << winding;
    SaddleLoop other{.saddle = kUpward, .winding = winding};
    const auto again =
        saddleLoopZero(gravity(2.5, 0.75, 0.0), &model::Parameters::g, 0.13, 1e-3, other, 1e-12);
    ASSERT_TRUE(again);
    EXPECT_NEAR(*again, *zero, 1e-10) << winding;
  }
  EXPECT_GT(unstableManifoldTurns(gravity(2.5, 0.75, *zero - 1e-6)), 3.0);
  EXPECT_LT(unstableManifoldTurns(gravity(2.5, 0.75, *zero + 1e-6)), 1.5);
}

// No saddle near: at kappa = 0.2, gamma = 3, g = 1.4 (Fig 1(a) above gamma
// 2.1, where the circular-drift orbit ends without a loop) the reduced
// equations have only the unstable fixed point moving down; and a zero with
// no sign change in reach is none.
TEST(SaddleLoop, NoLoopWithoutASaddleOrASignChange) {
  SaddleLoop loop{.saddle = kUpward, .winding = 1};
  EXPECT_FALSE(saddleLoopSplit(model::ReducedModel(gravity(3.0, 0.2, 1.4)), loop));
  EXPECT_FALSE(
      saddleLoopZero(gravity(3.0, 0.2, 1.4), &model::Parameters::g, 1.4, 1e-3, loop, 1e-12));
  // gamma = 3, kappa = 0.75: the split is negative from g = 0.1 up to
  // 0.1 + 255e-4 (the bracket's reach), far below the loop at 0.245.
  SaddleLoop low{.saddle = kUpward, .winding = 1};
  EXPECT_FALSE(
      saddleLoopZero(gravity(3.0, 0.75, 0.0), &model::Parameters::g, 0.1, 1e-4, low, 1e-12));
}

}  // namespace
}  // namespace spp::analysis
