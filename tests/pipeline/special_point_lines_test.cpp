#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "analysis/orbit_continuation.h"
#include "pipeline/continuation_run.h"
#include "scene/scene_loader.h"

// spp continue --param2's lines of a branch of orbits: a branch point of
// cycles that cannot be followed is warned of and left out, the branch's
// other points still followed.
namespace spp::pipeline {
namespace {

// The circular drift of Figs 2(d) and 3(d) (gamma = 3, kappa = 0.2, g = 0.7)
// given a branch point at its first orbit: the orbit's mirror image turns
// the other way, so no half-period map holds it and the point has no line.
// One warning on stderr names it; the call neither throws nor draws it.
TEST(SpecialPointLines, ABranchPointOfAnOrbitWithoutAMirrorIsWarnedOfAndLeftOut) {
  const scene::Scene scene =
      scene::loadScene(std::string(SPP_SOURCE_DIR) + "/scenes/gravity/circular_drift.toml");
  const model::ParameterInfo& g = continuationParameter("model.g", "--param");
  const model::ParameterInfo& gamma = continuationParameter("model.gamma", "--param2");
  ContinuationResult result = continueAttractor(scene, findAttractor(scene), g, 0.69);
  ASSERT_TRUE(result.orbits.has_value());
  ASSERT_FALSE(result.orbits->points.empty());
  EXPECT_EQ(result.orbits->points.front().motion.motion, analysis::Motion::kCircularDrift);
  result.orbits->special = {{.type = analysis::OrbitSpecialType::kBranchPoint,
                             .at = result.orbits->points.front(),
                             .after = 0}};
  testing::internal::CaptureStderr();
  const std::vector<analysis::SpecialLine> lines =
      specialPointLines(scene, result, gamma, {.to = 3.1});
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(lines.empty());
  EXPECT_EQ(said.rfind("spp: --param2: the branch point of cycles at 0.7 has no line: a branch "
                       "point of cycles is followed on an orbit that is its own mirror image",
                       0),
            0u)
      << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
}

}  // namespace
}  // namespace spp::pipeline
