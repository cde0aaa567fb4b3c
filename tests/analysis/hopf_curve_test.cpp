#include "analysis/hopf_curve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analytic.h"
#include "analysis/stability.h"
#include "model/parameter_list.h"
#include "support/parameters.h"

// The line of Hopf points of the straight fall in (gamma, g) against the
// closed form g*(gamma) (Eq. 48), from one Hopf point found by continuation
// in g: the line is solved to 1e-11 in its residual, so 1e-6 leaves room
// only for a wrong line (measured: 4e-15 at worst, over 113 points to
// gamma = 4). Eq. 48's line ends at gamma = 1.5, g = 0 for kappa = 0.75,
// where omega goes to 0: the ends asked for lie above it.
namespace spp::analysis {
namespace {

TEST(HopfLine, TheStraightFallsHopfLineIsGStarOfGamma) {
  const model::ParameterInfo& g = *model::findParameter("g");
  const model::ParameterInfo& gamma = *model::findParameter("gamma");
  const model::Parameters base = test::params(2.0, 0.75, 1.0);
  const EquilibriumBranch falling =
      continueEquilibrium(base, g, *fallingState(model::FullModel(base)), {.to = 0.5});
  ASSERT_EQ(falling.special.size(), 1u) << falling.stop;
  const EquilibriumPoint& hopf = falling.special[0].at;
  for (const double to : {1.8, 3.0, 4.0}) {
    const HopfLine line = continueHopfLine(base, g, gamma, hopf.state, hopf.param, {.to = to});
    ASSERT_GE(line.points.size(), 3u) << line.stop;
    EXPECT_NE(line.stop.find("reached"), std::string::npos) << line.stop;
    EXPECT_NEAR(line.points.back().param2, to, 1e-12);
    for (const HopfLinePoint& q : line.points) {
      model::Parameters at = base;
      at.gamma = q.param2;
      EXPECT_NEAR(q.param, hopfForceGravity(at), 1e-6) << "gamma = " << q.param2;
      EXPECT_GT(q.omega, 0.0);
    }
  }
}

}  // namespace
}  // namespace spp::analysis
