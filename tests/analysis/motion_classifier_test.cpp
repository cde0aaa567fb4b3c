#include "analysis/motion_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "model/angles.h"

// The classifier on synthetic trajectories: every sample is a formula of t
// (no integration), so each case is exactly the shape it is named after.
// Each motion comes with a neighbour that differs in the one property the
// criterion looks at, and must come out differently.
namespace spp::analysis {
namespace {

using model::kPi;
using model::kTwoPi;

constexpr double kStart = 1500.0, kDuration = 500.0, kDt = 0.01;

// The gravity-like force of Fig 1(b): the straight-falling fixed point is at
// (phi, psi) = (3 pi / 2, pi / 2), the saddle at (pi / 2, pi / 2).
model::Parameters gravity() {
  model::Parameters p;
  p.gamma = 3.0;
  p.kappa = 0.75;
  p.g = 0.5;
  return p;
}

struct State {
  double x = 0, y = 0, v = 0, phi = 0, psi = 0, s = 0;
};

// Samples every 0.01 over [1500, 2000], phi and psi folded as the program
// samples them.
std::vector<TrajectorySample> sample(const std::function<State(double)>& at) {
  std::vector<TrajectorySample> out;
  const auto n = static_cast<int>(std::lround(kDuration / kDt));
  for (int i = 0; i <= n; ++i) {
    const double t = kStart + i * kDt;
    const State s = at(t);
    out.push_back({t, s.x, s.y, s.v, model::wrap(s.phi, kTwoPi), model::wrap(s.psi, kPi), s.s});
  }
  return out;
}

// A loop around the straight-falling point: phi = 3 pi/2 + a cos(theta),
// psi = pi/2 + psiOf(theta), theta = 2 pi t / period; v and s oscillate
// with it.
std::vector<TrajectorySample> loop(
    double period, double a, const std::function<double(double)>& psiOf,
    const std::function<double(double)>& scale = [](double) { return 1.0; }) {
  return sample([=](double t) {
    const double th = kTwoPi * t / period, k = scale(t);
    State s;
    s.phi = 1.5 * kPi + k * a * std::cos(th);
    s.psi = 0.5 * kPi + k * psiOf(th);
    s.v = 1.7 + k * 0.2 * std::cos(2 * th + 0.3);
    s.s = 2.0 + k * 0.5 * std::cos(th + 0.7);
    return s;
  });
}

double oneMaximum(double th) { return std::sin(th); }
double twoMaxima(double th) { return 0.6 * std::sin(th) + 0.6 * std::sin(2 * th); }
double threeMaxima(double th) { return 0.4 * std::sin(th) + 0.8 * std::sin(3 * th); }

std::string describe(const Classification& c) {
  return std::string(toString(c.motion)) + (c.settled ? " settled" : " not settled") +
         (c.periodic ? " periodic" : "") + ": " + c.reason;
}

// ---------------------------------------------------------------------------
// Fixed points and the amplitude floor.

TEST(MotionClassifier, A1e9WobbleAroundAStraightStateIsStraight) {
  // Integrator noise, far below the floor: phi, psi by 1e-9 rad, v and s by 1e-9.
  const auto c = classifyTrajectory(sample([](double t) {
                                      State s;
                                      s.phi = 1.5 * kPi + 1e-9 * std::cos(0.8 * t);
                                      s.psi = 0.5 * kPi + 1e-9 * std::sin(0.8 * t);
                                      s.v = 1.2 * (1 + 1e-9 * std::sin(1.6 * t));
                                      s.s = 2.0 * (1 + 1e-9 * std::cos(0.8 * t));
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kStraight) << describe(c);
  EXPECT_TRUE(c.settled);
  EXPECT_FALSE(c.periodic);
  EXPECT_FALSE(c.period);
  ASSERT_TRUE(c.phi && c.psi && c.elongation);
  EXPECT_NEAR(*c.phi, 1.5 * kPi, 1e-8);
  EXPECT_NEAR(*c.psi, 0.5 * kPi, 1e-8);
  EXPECT_EQ(*c.elongation, "perpendicular");
}

// The same loop 1e-4 rad across is a real (small) zigzag: above the floor.
TEST(MotionClassifier, A1e4LoopAroundTheStraightStateIsZigzag1) {
  const auto c =
      classifyTrajectory(loop(8.0, 1e-4, [](double th) { return 1e-4 * std::sin(th); }), gravity());
  EXPECT_EQ(c.motion, Motion::kZigzag1) << describe(c);
  EXPECT_TRUE(c.periodic);
  ASSERT_TRUE(c.period);
  EXPECT_NEAR(*c.period, 8.0, 1e-4);
  EXPECT_FALSE(c.elongation);
}

TEST(MotionClassifier, SpeedBelowTheStillThresholdIsMotionless) {
  const auto c = classifyTrajectory(sample([](double t) {
                                      State s;
                                      s.v = 1e-9 * std::exp(-(t - kStart));
                                      s.phi = std::sin(t);  // undefined without speed: noise
                                      s.psi = std::cos(3 * t);
                                      s.s = 1.0;
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kMotionless) << describe(c);
  EXPECT_TRUE(c.settled);
  EXPECT_FALSE(c.elongation);
}

// On the pitchfork line (or at gamma = 0 with no force) v falls as t^(-1/2):
// dv/dt = -(1 + B) v^3. The direction has settled to 1e-10 long ago.
TEST(MotionClassifier, AlgebraicDecayToRestIsMotionlessNotSettled) {
  const double b = 1.0 / 3.0;
  const auto c = classifyTrajectory(sample([=](double t) {
                                      State s;
                                      s.v = 1.0 / std::sqrt(2 * (1 + b) * t);
                                      s.phi = 1e-10 * std::sin(40 * t);
                                      s.psi = 1e-10 * std::cos(30 * t);
                                      s.s = 1.0 + 0.6 * s.v * s.v;
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kMotionless) << describe(c);
  EXPECT_FALSE(c.settled);
  EXPECT_FALSE(c.periodic);
  EXPECT_FALSE(c.period);
  EXPECT_FALSE(c.elongation);
  EXPECT_FALSE(c.reason.empty());
}

TEST(MotionClassifier, ExponentialDecayToRestIsMotionlessNotSettled) {
  const auto c = classifyTrajectory(sample([](double t) {
                                      State s;
                                      s.v = 1e-3 * std::exp(-0.01 * (t - kStart));
                                      s.phi = 0.0;
                                      s.psi = 0.0;
                                      s.s = 1.0;
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kMotionless) << describe(c);
  EXPECT_FALSE(c.settled);
}

// Neighbours of the decay to rest: v settling on a finite speed (slowly, or
// done) is straight.
TEST(MotionClassifier, SpeedSettlingOnAFiniteValueIsStraight) {
  auto at = [](double excess, double rate) {
    return sample([=](double t) {
      State s;
      s.v = 0.3 + excess * std::exp(-rate * (t - kStart));
      s.phi = 0.0;
      s.psi = 0.0;
      s.s = 1.0 + 0.5 * s.v * s.v;
      return s;
    });
  };
  const auto settling = classifyTrajectory(at(0.01, 0.002), gravity());
  EXPECT_EQ(settling.motion, Motion::kStraight) << describe(settling);
  EXPECT_FALSE(settling.settled);
  // At a constant speed, the shape alone still relaxing: straight, not settled.
  const auto shape = classifyTrajectory(sample([](double t) {
                                          State s;
                                          s.v = 0.3;
                                          s.s = 1.0 + 0.01 * std::exp(-0.002 * (t - kStart));
                                          return s;
                                        }),
                                        gravity());
  EXPECT_EQ(shape.motion, Motion::kStraight) << describe(shape);
  EXPECT_FALSE(shape.settled);
  const auto settled = classifyTrajectory(at(0.0, 0.0), gravity());
  EXPECT_EQ(settled.motion, Motion::kStraight) << describe(settled);
  EXPECT_TRUE(settled.settled);
  ASSERT_TRUE(settled.elongation);
  EXPECT_EQ(*settled.elongation, "parallel");
}

// Near a Hopf line the loop around the straight state shrinks as t^(-1/2):
// never a zigzag, but the straight motion it approaches, not settled.
TEST(MotionClassifier, SlowlyDecayingOscillationIsStraightNotSettled) {
  const auto c = classifyTrajectory(loop(
                                        8.0, 0.3, [](double th) { return 0.3 * std::sin(th); },
                                        [](double t) { return std::sqrt(kStart / t); }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kStraight) << describe(c);
  EXPECT_FALSE(c.settled);
  EXPECT_FALSE(c.periodic);
  EXPECT_FALSE(c.period);
  // Still slower: 1.5 % over the window, as on the line after 12,000 time units.
  const auto slower =
      classifyTrajectory(loop(
                             8.0, 0.3, [](double th) { return 0.3 * std::sin(th); },
                             [](double t) { return std::sqrt(12000.0 / (t + 10500.0)); }),
                         gravity());
  EXPECT_EQ(slower.motion, Motion::kStraight) << describe(slower);
  EXPECT_FALSE(slower.settled);
  EXPECT_FALSE(slower.periodic);
}

// Its neighbours: the same loop at a constant size is zigzag-1; shrinking
// onto a finite loop, or growing, it is neither straight nor a zigzag yet.
TEST(MotionClassifier, OscillationSettlingOnAFiniteLoopIsUnclassifiedNotSettled) {
  auto onto = [](const std::function<double(double)>& scale) {
    return classifyTrajectory(loop(
                                  8.0, 0.3, [](double th) { return 0.3 * std::sin(th); }, scale),
                              gravity());
  };
  const auto steady = onto([](double) { return 1.0; });
  EXPECT_EQ(steady.motion, Motion::kZigzag1) << describe(steady);
  EXPECT_TRUE(steady.settled);
  const auto shrinking = onto([](double t) { return 1.0 + 0.3 * std::exp(-0.003 * (t - kStart)); });
  EXPECT_EQ(shrinking.motion, Motion::kUnclassified) << describe(shrinking);
  EXPECT_FALSE(shrinking.settled);
  EXPECT_FALSE(shrinking.periodic);
  const auto growing = onto([](double t) { return 1.0 - 0.3 * std::exp(-0.003 * (t - kStart)); });
  EXPECT_EQ(growing.motion, Motion::kUnclassified) << describe(growing);
  EXPECT_FALSE(growing.settled);
  EXPECT_FALSE(growing.periodic);
}

// A loop whose phi swing shrinks while its psi swing grows is not contracting
// onto the straight point, though its largest excursion falls.
TEST(MotionClassifier, LoopShrinkingInOneVariableOnlyIsUnclassifiedNotSettled) {
  const auto c = classifyTrajectory(sample([](double t) {
                                      const double th = kTwoPi * t / 8.0;
                                      const double k = std::sqrt(kStart / t);
                                      State s;
                                      s.phi = 1.5 * kPi + 1.2 * k * std::cos(th);
                                      s.psi = 0.5 * kPi + 0.3 / k * std::sin(th);
                                      s.v = 1.7 + 0.1 * std::cos(2 * th);
                                      s.s = 2.0 + 0.2 * std::sin(th);
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kUnclassified) << describe(c);
  EXPECT_FALSE(c.settled);
  EXPECT_FALSE(c.periodic);
}

// ---------------------------------------------------------------------------
// Loops around the straight point.

TEST(MotionClassifier, LoopWithOnePsiMaximumIsZigzag1) {
  const auto c = classifyTrajectory(loop(8.4, 0.9, oneMaximum), gravity());
  EXPECT_EQ(c.motion, Motion::kZigzag1) << describe(c);
  EXPECT_TRUE(c.periodic);
  EXPECT_TRUE(c.settled);
  ASSERT_TRUE(c.period && c.omega);
  EXPECT_NEAR(*c.period, 8.4, 1e-4);
  EXPECT_NEAR(*c.omega, kTwoPi / 8.4, 1e-5);
  EXPECT_FALSE(c.eta);
  EXPECT_FALSE(c.phi);
  EXPECT_FALSE(c.elongation);
}

TEST(MotionClassifier, LoopWithThreePsiMaximaIsZigzag2) {
  const auto c = classifyTrajectory(loop(18.5, 2.0, threeMaxima), gravity());
  EXPECT_EQ(c.motion, Motion::kZigzag2) << describe(c);
  EXPECT_TRUE(c.periodic);
  ASSERT_TRUE(c.period);
  EXPECT_NEAR(*c.period, 18.5, 1e-4);
}

TEST(MotionClassifier, LoopWithTwoPsiMaximaIsUnclassifiedPeriodic) {
  const auto c = classifyTrajectory(loop(12.0, 1.0, twoMaxima), gravity());
  EXPECT_EQ(c.motion, Motion::kUnclassified) << describe(c);
  EXPECT_TRUE(c.periodic);
  EXPECT_TRUE(c.settled);
  ASSERT_TRUE(c.period);
  EXPECT_NEAR(*c.period, 12.0, 1e-4);
  EXPECT_NE(c.reason.find("2.00 psi maxima"), std::string::npos) << c.reason;
}

// phi swinging through more than 2 pi without winding (4 maxima of v a
// period in the program's case): a mixture of circling and zigzag, not a
// zigzag-2, though psi has three maxima. Its neighbour, a swing just inside
// 2 pi, is a zigzag.
TEST(MotionClassifier, PhiSwingingBeyondTwoPiIsAMixtureNotAZigzag) {
  const auto mixture = classifyTrajectory(loop(60.0, 3.3, threeMaxima), gravity());
  EXPECT_EQ(mixture.motion, Motion::kUnclassified) << describe(mixture);
  EXPECT_TRUE(mixture.periodic);
  ASSERT_TRUE(mixture.period);
  EXPECT_NEAR(*mixture.period, 60.0, 1e-3);
  EXPECT_NE(mixture.reason.find("more than 2 pi"), std::string::npos) << mixture.reason;

  const auto inside = classifyTrajectory(loop(60.0, 3.0, threeMaxima), gravity());
  EXPECT_EQ(inside.motion, Motion::kZigzag2) << describe(inside);
  const auto mixture1 = classifyTrajectory(loop(60.0, 3.3, oneMaximum), gravity());
  EXPECT_EQ(mixture1.motion, Motion::kUnclassified) << describe(mixture1);
  EXPECT_TRUE(mixture1.periodic);
  const auto inside1 = classifyTrajectory(loop(60.0, 3.0, oneMaximum), gravity());
  EXPECT_EQ(inside1.motion, Motion::kZigzag1) << describe(inside1);
}

// A loop of the zigzag-1 shape that does not go around the straight point
// (it lies beside it) is no zigzag.
TEST(MotionClassifier, LoopBesideTheStraightPointIsUnclassified) {
  const auto c = classifyTrajectory(sample([](double t) {
                                      const double th = kTwoPi * t / 8.0;
                                      State s;
                                      s.phi = 1.5 * kPi + 1.2 + 0.3 * std::cos(th);
                                      s.psi = 0.5 * kPi + 0.3 * std::sin(th);
                                      s.v = 1.7 + 0.1 * std::cos(th);
                                      s.s = 2.0 + 0.2 * std::sin(th);
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kUnclassified) << describe(c);
  EXPECT_TRUE(c.periodic);
  EXPECT_NE(c.reason.find("straight fixed point"), std::string::npos) << c.reason;
}

// Two incommensurate frequencies: the returns never repeat.
TEST(MotionClassifier, QuasiPeriodicOrbitIsUnclassifiedAndSettled) {
  const double w1 = kTwoPi / 8.0, w2 = w1 * std::sqrt(2.0);
  const auto c =
      classifyTrajectory(sample([=](double t) {
                           State s;
                           s.phi = 1.5 * kPi + 0.9 * std::cos(w1 * t) + 0.3 * std::cos(w2 * t);
                           s.psi = 0.5 * kPi + 0.8 * std::sin(w1 * t) + 0.3 * std::sin(w2 * t);
                           s.v = 1.7 + 0.1 * std::cos(w2 * t);
                           s.s = 2.0 + 0.2 * std::sin(w1 * t);
                           return s;
                         }),
                         gravity());
  EXPECT_EQ(c.motion, Motion::kUnclassified) << describe(c);
  EXPECT_FALSE(c.periodic);
  EXPECT_FALSE(c.period);
  EXPECT_TRUE(c.settled) << c.reason;
}

// ---------------------------------------------------------------------------
// Winding orbits.

// phi winds at omega; psi, v, s oscillate once a turn; the centre drifts by
// `drift` times the mean speed along the angle `heading`.
std::vector<TrajectorySample> circle(double period, double drift, double heading,
                                     double psiWobble = 0.05) {
  const double w = kTwoPi / period, v0 = 1.5, r = v0 / w;
  return sample([=](double t) {
    State s;
    s.phi = w * t;
    s.psi = 0.9 + psiWobble * std::sin(w * t);
    s.v = v0 + 0.1 * std::cos(w * t);
    s.s = 1.2 + 0.1 * std::sin(w * t);
    s.x = r * std::sin(w * t) + drift * v0 * std::cos(heading) * t;
    s.y = -r * std::cos(w * t) + drift * v0 * std::sin(heading) * t;
    return s;
  });
}

TEST(MotionClassifier, CircularWithATinyDriftIsCircularWithoutEta) {
  const auto c = classifyTrajectory(circle(10.0, 1e-5, 0.3), gravity());
  EXPECT_EQ(c.motion, Motion::kCircular) << describe(c);
  EXPECT_TRUE(c.periodic);
  ASSERT_TRUE(c.period);
  EXPECT_NEAR(*c.period, 10.0, 1e-4);
  EXPECT_FALSE(c.eta);
}

TEST(MotionClassifier, CircularWithAClearDriftIsCircularDriftWithEta) {
  const auto right = classifyTrajectory(circle(10.0, 0.05, -0.15), gravity());
  EXPECT_EQ(right.motion, Motion::kCircularDrift) << describe(right);
  ASSERT_TRUE(right.eta);
  EXPECT_NEAR(*right.eta, -0.15, 1e-3);
  // The mirror image drifts to the left: folded into (-pi/2, pi/2).
  const auto left = classifyTrajectory(circle(10.0, 0.05, kPi + 0.15), gravity());
  EXPECT_EQ(left.motion, Motion::kCircularDrift) << describe(left);
  ASSERT_TRUE(left.eta);
  EXPECT_NEAR(*left.eta, -0.15, 1e-3);
}

// A winding orbit that repeats only every second turn is not the paper's
// circular motion.
TEST(MotionClassifier, WindingOrbitRepeatingAfterTwoTurnsIsUnclassifiedPeriodic) {
  const double w = kTwoPi / 10.0;
  const auto c = classifyTrajectory(sample([=](double t) {
                                      State s;
                                      s.phi = w * t;
                                      s.psi = 0.9 + 0.05 * std::sin(0.5 * w * t + 1.0);
                                      s.v = 1.5 + 0.1 * std::cos(w * t);
                                      s.s = 1.2;
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kUnclassified) << describe(c);
  EXPECT_TRUE(c.periodic);
  ASSERT_TRUE(c.period);
  EXPECT_NEAR(*c.period, 20.0, 1e-3);
}

// The free circular motion: psi, v, s constant; phi turning uniformly, here
// only four times in the window (gamma just above gamma_c).
TEST(MotionClassifier, UniformRotationIsCircular) {
  const double w = 0.05;
  const auto c = classifyTrajectory(sample([=](double t) {
                                      State s;
                                      s.phi = -w * t;
                                      s.psi = 2.0;
                                      s.v = 0.3;
                                      s.s = 0.2;
                                      s.x = -s.v / w * std::sin(w * t);
                                      s.y = -s.v / w * std::cos(w * t);
                                      return s;
                                    }),
                                    gravity());
  EXPECT_EQ(c.motion, Motion::kCircular) << describe(c);
  ASSERT_TRUE(c.omega);
  EXPECT_NEAR(*c.omega, w, 1e-9);
  EXPECT_FALSE(c.eta);

  // Its neighbour: the same rotation slowing down (as at gamma = gamma_c,
  // where omega0 -> 0) is no settled circular motion.
  const auto slowing = classifyTrajectory(sample([=](double t) {
                                            State s;
                                            s.phi = -w * kStart * std::log(t);
                                            s.psi = 2.0;
                                            s.v = 0.3;
                                            s.s = 0.2;
                                            return s;
                                          }),
                                          gravity());
  EXPECT_EQ(slowing.motion, Motion::kUnclassified) << describe(slowing);
  EXPECT_FALSE(slowing.settled);
  EXPECT_FALSE(slowing.periodic);
}

// ---------------------------------------------------------------------------
// A round body (b = 0, s = 0): no axis, so psi and the elongation are null.

TEST(MotionClassifier, RoundBodyHasNoElongation) {
  model::Parameters p = gravity();
  p.b = 0.0;
  const auto round = classifyTrajectory(sample([](double t) {
                                          State s;
                                          s.v = 1.1;
                                          s.phi = 1.5 * kPi;
                                          // psi is meaningless at s = 0
                                          s.psi = std::fmod(t * 7.31, kPi);
                                          s.s = 0.0;
                                          return s;
                                        }),
                                        p);
  EXPECT_EQ(round.motion, Motion::kStraight) << describe(round);
  EXPECT_TRUE(round.settled);
  ASSERT_TRUE(round.phi);
  EXPECT_NEAR(*round.phi, 1.5 * kPi, 1e-12);
  EXPECT_FALSE(round.psi);
  EXPECT_FALSE(round.elongation);

  // Deformed, the same motion has an axis.
  const auto deformed = classifyTrajectory(sample([](double) {
                                             State s;
                                             s.v = 1.1;
                                             s.phi = 1.5 * kPi;
                                             s.psi = 0.5 * kPi;
                                             s.s = 0.4;
                                             return s;
                                           }),
                                           gravity());
  EXPECT_EQ(deformed.motion, Motion::kStraight) << describe(deformed);
  ASSERT_TRUE(deformed.elongation);
  EXPECT_EQ(*deformed.elongation, "perpendicular");
}

}  // namespace
}  // namespace spp::analysis
