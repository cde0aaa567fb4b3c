#include "pipeline/portrait_figure.h"

#include <gtest/gtest.h>

#include <string>

#include "scene/scene_loader.h"

namespace spp::pipeline {
namespace {

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes/";

// Fig 10(c): the reduced equations at g = 0.245132 hold two circular-drift
// orbits, left- and right-moving; the legend tells them apart by the way phi
// winds, and each says the way its own curve goes.
TEST(ScenePortrait, TwoAttractorsOfOneNameAreToldApartByTheirWinding) {
  const frame::PhasePortrait p =
      scenePortrait(scene::loadScene(kScenes + "paper/fig10c_reduced_g0245132.toml"));
  ASSERT_EQ(p.curves.size(), 2u);
  EXPECT_NE(p.curves[0].label, p.curves[1].label);
  for (const frame::PhaseCurve& c : p.curves) {
    ASSERT_EQ(c.label.rfind("circular-drift, ", 0), 0u) << c.label;
    double wound = 0;
    for (std::size_t i = 1; i < c.points.size(); ++i)
      wound += std::remainder(c.points[i].x() - c.points[i - 1].x(), 2 * M_PI);
    EXPECT_EQ(c.label.find(wound > 0 ? "increasing" : "decreasing") != std::string::npos, true)
        << c.label << " winds " << wound;
  }
}

// Attractors of different names keep their names alone (Fig 1(a)'s three).
TEST(ScenePortrait, DistinctAttractorsKeepTheirNames) {
  const frame::PhasePortrait p =
      scenePortrait(scene::loadScene(kScenes + "gravity/coexistence.toml"));
  ASSERT_GE(p.curves.size(), 2u);
  for (const frame::PhaseCurve& c : p.curves)
    EXPECT_EQ(c.label.find("increasing"), std::string::npos) << c.label;
}

}  // namespace
}  // namespace spp::pipeline
