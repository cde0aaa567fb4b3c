#include "pipeline/boundary_refinement.h"

#include <gtest/gtest.h>

#include "analysis/analytic.h"
#include "scene/sweep.h"

namespace spp::pipeline {
namespace {

// Two columns of the gamma-g plane at kappa = 0.75 (Fig 1(b)), straddling
// the Hopf line g* (about 1.58 at gamma = 2.5 and 2.76 at gamma = 3):
// straight-falling above it, an oscillation below.
scene::Sweep hopfSweep() {
  return scene::parseSweep(R"(base = "../scenes/gravity/circular_drift_kappa075.toml"
[sweep]
x = { key = "model.gamma", from = 2.5, to = 3.0, steps = 2 }
y = { key = "model.g", from = 1.0, to = 3.5, steps = 3 }
[time]
transient = 1500.0
duration = 300.0
)",
                           std::string(SPP_SOURCE_DIR) + "/tests/refine.toml");
}

TEST(BoundaryRefinement, BisectionsFindTheHopfLineToTheirResolution) {
  const scene::Sweep sweep = hopfSweep();
  const std::vector<SweepPoint> grid = runSweep(sweep, SweepSettings{}, {});
  const int bisections = 6;
  const Refinement r = refineBoundaries(sweep, grid, bisections, false, 0, {});
  ASSERT_GE(r.edges, 2) << "a boundary crosses each column";
  EXPECT_EQ(r.runs, r.edges * bisections);
  // Each crossing on a vertical side lies on g*, within the bisection's
  // resolution (the spacing over 2^6: 0.0195; found 0.005 and 0.008 off).
  const double resolution = sweep.y->spacing() / 64;
  int checked = 0;
  for (const frame::Vec2& p : r.boundaries.points) {
    for (const double gamma : {2.5, 3.0}) {
      if (std::abs(p.x() - gamma) > 1e-12) continue;
      model::Parameters params = sweep.runAt(0, 0, 0).parameters;
      params.gamma = gamma;
      EXPECT_NEAR(p.y(), analysis::hopfForceGravity(params), resolution) << "gamma " << gamma;
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);
  EXPECT_GT(r.equivalentGridRuns, 100.0 * static_cast<double>(grid.size() + r.runs))
      << "a grid as fine costs over a hundred times as much";
}

TEST(BoundaryRefinement, AGridOfOneMotionHasNoBoundary) {
  scene::Sweep sweep = scene::parseSweep(R"(base = "../scenes/gravity/straight_falling.toml"
[sweep]
x = { key = "model.gamma", from = 1.9, to = 2.0, steps = 2 }
y = { key = "model.g", from = 1.0, to = 1.2, steps = 2 }
)",
                                         std::string(SPP_SOURCE_DIR) + "/tests/refine.toml");
  const Refinement r = refineBoundaries(sweep, runSweep(sweep, SweepSettings{}, {}), 4, false, 0, {});
  EXPECT_EQ(r.edges, 0);
  EXPECT_TRUE(r.boundaries.points.empty());
}

}  // namespace
}  // namespace spp::pipeline
