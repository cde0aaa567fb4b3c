#include "integrate/rk4.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/full_model.h"
#include "support/trajectory.h"
#include "support/zigzag_gravity.h"

namespace spp::integrate {
namespace {

using model::FullModel;

using test::zigzagGravity;

TEST(Rk4, ConvergesAtFourthOrder) {
  const FullModel m(zigzagGravity());
  const double tEnd = 4.0;
  std::vector<FullModel::State> runs;
  for (double dt : {0.04, 0.02, 0.01, 0.005})
    runs.push_back(test::rk4To(m, test::zigzagGravityStart(), tEnd, dt));
  // Differences of successive halvings shrink by 2^4 = 16 for a fourth-order method.
  for (std::size_t i = 0; i + 2 < runs.size(); ++i) {
    const double ratio = (runs[i] - runs[i + 1]).norm() / (runs[i + 1] - runs[i + 2]).norm();
    EXPECT_NEAR(ratio, 16.0, 1.0) << "halving " << i;
    RecordProperty("ratio_" + std::to_string(i), std::to_string(ratio));
    std::printf("RK4 error ratio, dt = %g -> %g: %.3f\n", 0.04 / (1 << i), 0.02 / (1 << i), ratio);
  }
}

// Collects every sample.
struct AllSamples {
  std::vector<double> t;
  std::vector<FullModel::State> y;
  void sample(double time, const FullModel::State& s) {
    t.push_back(time);
    y.push_back(s);
  }
  void stepped(double) {}
};

TEST(Rk4, SamplesFallAtExactTimesAndDoNotBendTheTrajectory) {
  const FullModel m(zigzagGravity());
  // 0.0137 is no multiple of dt = 1e-3: samples come from the step's interpolant.
  AllSamples fine, coarse;
  integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, SampleClock(1.0, 0.0137, 3.0), fine);
  integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, SampleClock(1.0, 0.0274, 3.0), coarse);
  ASSERT_EQ(fine.t.size(), 146u);
  for (std::size_t k = 0; k < fine.t.size(); ++k) {
    EXPECT_DOUBLE_EQ(fine.t[k], 1.0 + static_cast<double>(k) * 0.0137);
  }
  // Every other fine sample is a coarse one: the same steps, the same values.
  for (std::size_t k = 0; k < coarse.t.size(); ++k) {
    EXPECT_EQ(coarse.y[k], fine.y[2 * k]) << "sample " << k;
  }
  // And the interpolant is accurate: against a run of dt = 1e-4.
  AllSamples reference;
  integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-4, SampleClock(1.0, 0.0137, 3.0), reference);
  for (std::size_t k = 0; k < fine.t.size(); ++k) {
    EXPECT_LT((fine.y[k] - reference.y[k]).norm(), 1e-8) << "t = " << fine.t[k];
  }
}

TEST(Rk4, ReportsABlowUpWithItsTime) {
  const FullModel m(zigzagGravity());
  AllSamples sink;
  try {
    integrateRk4(m, test::zigzagGravityStart(), 0.0, 2.0, SampleClock(0.0, 1.0, 100.0), sink);
    FAIL() << "dt = 2 must blow up";
  } catch (const NumericalFailure& f) {
    EXPECT_GT(f.time(), 0.0);
    EXPECT_LE(f.time(), 100.0);
    EXPECT_EQ(f.state().size(), 6u);
  }
}

}  // namespace
}  // namespace spp::integrate
