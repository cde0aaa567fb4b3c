#include "integrate/dopri5.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/full_model.h"
#include "model/reduced_model.h"
#include "support/trajectory.h"
#include "support/zigzag_gravity.h"

namespace spp::integrate {
namespace {

using model::FullModel;

using test::zigzagGravity;

struct AllSamples {
  std::vector<double> t;
  std::vector<FullModel::State> y;
  StepStatistics stats;
  void sample(double time, const FullModel::State& s) {
    t.push_back(time);
    y.push_back(s);
  }
  void stepped(double) {}
};

TEST(Dopri5, MeetsItsToleranceAgainstAConvergedRun) {
  const FullModel m(zigzagGravity());
  const double tEnd = 20.0;
  // The reference: RK4 at dt = 1e-4 (the paper's step) has a global error near
  // 1e-12 here; its dt / 2 run agrees with it to that.
  const FullModel::State reference = test::rk4To(m, test::zigzagGravityStart(), tEnd, 1e-4);
  const FullModel::State half = test::rk4To(m, test::zigzagGravityStart(), tEnd, 5e-5);
  ASSERT_LT((reference - half).norm(), 1e-10);
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    const FullModel::State y =
        test::dopri5To(m, test::zigzagGravityStart(), tEnd, rtol, rtol * 1e-3);
    const double error = (y - reference).norm();
    std::printf("dopri5 rtol %g: global error at t = %g is %.3g\n", rtol, tEnd, error);
    // Local tolerances add up over the run: the global error stays within a
    // hundred times the tolerance on this orbit.
    EXPECT_LT(error, 100.0 * rtol) << "rtol = " << rtol;
  }
}

TEST(Dopri5, DenseOutputIsExactInTimeAndIndependentOfTheSampling) {
  const FullModel m(zigzagGravity());
  const Dopri5Settings settings{1e-10, 1e-13, 1e-4};
  AllSamples fine, coarse;
  // Binary fractions, so that 5 k * (1/64) and k * (5/64) are the same double.
  integrateDopri5(m, test::zigzagGravityStart(), 0.0, settings, SampleClock(2.0, 1.0 / 64, 12.0),
                  fine);
  integrateDopri5(m, test::zigzagGravityStart(), 0.0, settings, SampleClock(2.0, 5.0 / 64, 12.0),
                  coarse);
  ASSERT_EQ(fine.t.size(), 641u);
  ASSERT_EQ(coarse.t.size(), 129u);
  EXPECT_DOUBLE_EQ(fine.t.back(), 12.0);
  for (std::size_t k = 0; k < coarse.t.size(); ++k) {
    EXPECT_EQ(coarse.y[k], fine.y[5 * k]) << "t = " << coarse.t[k];
  }
  // Samples between steps are accurate to the tolerance, not to the step.
  for (std::size_t k = 0; k < fine.t.size(); k += 97) {
    const FullModel::State ref = test::rk4To(m, test::zigzagGravityStart(), fine.t[k], 1e-4);
    EXPECT_LT((fine.y[k] - ref).norm(), 1e-8) << "t = " << fine.t[k];
  }
}

TEST(Dopri5, StopsWhereTheReducedEquationsBecomeSingular) {
  // Under gravity with gamma < 0 the cubic has no positive root once sin(phi) > 0.
  model::Parameters p;
  p.gamma = -0.5;
  p.kappa = 0.2;
  p.g = 0.5;
  const model::ReducedModel m(p);
  model::ReducedModel::State y(0.0, 0.0, 1.0, 1.5);
  struct Null {
    void sample(double, const model::ReducedModel::State&) {}
    void stepped(double) {}
  } sink;
  EXPECT_THROW(integrateDopri5(m, y, 0.0, Dopri5Settings{}, SampleClock(0.0, 1.0, 10.0), sink),
               NumericalFailure);
}

// gamma 0.6, kappa 0.5 and h = h* = 0.3: the trap of the two tests below.
model::Parameters trappedAtHStar() {
  model::Parameters p;
  p.gamma = 0.6;
  p.kappa = 0.5;
  p.h = 0.3;
  return p;
}

// The electric force at h = h* = |b| gamma (gamma 0.6, kappa 0.5: a row of
// Fig 6's line), from phi = 0: the state is trapped by the s = 0 line and
// steps of 3e-7 were taken and rejected by the million (1.9e6 of them, 1.3 s)
// before the step shrank to the collapse floor at t = 0.415. A block of a
// hundred thousand steps that hardly advances is the same collapse, said
// at its end.
TEST(Dopri5, StepsThatStopAdvancingAreACollapse) {
  model::Parameters p = trappedAtHStar();
  const model::ReducedModel m(p);
  const model::ReducedModel::State y(0.0, 0.0, 0.0, 1.2);
  struct Counting {
    long steps = 0;
    void sample(double, const model::ReducedModel::State&) {}
    void stepped(double) { ++steps; }
  } sink;
  try {
    integrateDopri5(m, y, 0.0, Dopri5Settings{}, SampleClock(0.0, 0.05, 240.0), sink);
    FAIL() << "the run went through";
  } catch (const NumericalFailure& f) {
    EXPECT_NE(std::string(f.what()).find("the adaptive step size collapsed"), std::string::npos)
        << f.what();
    EXPECT_LT(f.time(), 0.1);
    EXPECT_LE(sink.steps, kCollapseSteps);
  }
  // A little off the trap (h = 0.35) the same start runs its whole time.
  p.h = 0.35;
  EXPECT_NO_THROW(integrateDopri5(model::ReducedModel(p), y, 0.0, Dopri5Settings{},
                                  SampleClock(0.0, 0.05, 240.0), sink));
}

// The collapse rule's count is carried by checkpoints: the trapped run taken
// up at t = 0.01, part of the way through its block, fails at the time the
// whole run fails (a count started afresh would go on for another block).
TEST(Dopri5, ARunTakenUpFailsWhereTheWholeRunFails) {
  const model::ReducedModel m(trappedAtHStar());
  const model::ReducedModel::State y(0.0, 0.0, 0.0, 1.2);
  const SampleClock clock(0.0, 1e-3, 1.0);
  struct Null {
    void sample(double, const model::ReducedModel::State&) {}
    void stepped(double) {}
  } sink;
  auto failureTime = [&](auto&& integrate) {
    try {
      integrate();
    } catch (const NumericalFailure& f) {
      return f.time();
    }
    return -1.0;
  };
  std::vector<Checkpoint<model::ReducedModel::State>> taken;
  CheckpointRecorder<model::ReducedModel::State> recorder(
      {10}, [&](std::size_t, const Checkpoint<model::ReducedModel::State>& c) {
        taken.push_back(c);
        return true;
      });
  const double whole =
      failureTime([&] { integrateDopri5(m, y, 0.0, Dopri5Settings{}, clock, sink, &recorder); });
  ASSERT_GT(whole, 0.01);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_GT(taken[0].windowSteps, 0);
  const double resumed =
      failureTime([&] { integrateDopri5From(m, taken[0], Dopri5Settings{}, clock, sink); });
  EXPECT_EQ(resumed, whole);
}

}  // namespace
}  // namespace spp::integrate
