#include "pipeline/classify_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/analytic.h"
#include "output/classification_json.h"
#include "scene/scene_loader.h"
#include "support/shipped_scenes.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;
const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes/";

analysis::Classification classifyFile(const std::string& scene,
                                      std::initializer_list<const char*> sets = {}) {
  std::vector<scene::Override> overrides;
  for (const char* s : sets) overrides.push_back(scene::parseOverride(s));
  return classifyRun(scene::loadScene(kScenes + scene, overrides).run);
}

class ShippedScene : public testing::TestWithParam<test::ShippedScene> {};

TEST_P(ShippedScene, IsNamedAfterItsMotion) {
  const analysis::Classification c = classifyFile(GetParam().path);
  EXPECT_EQ(c.motion, GetParam().motion) << output::classificationJson(c) << " " << c.reason;
}

INSTANTIATE_TEST_SUITE_P(Paper, ShippedScene, testing::ValuesIn(test::shippedScenes()),
                         [](const testing::TestParamInfo<test::ShippedScene>& param) {
                           return test::testNameOf(param.param.path);
                         });

// Gravity, kappa = 0.2, gamma = 3, g = 1: three attractors from three states;
// zigzag-2 at about half the zigzag-1 frequency (the paper's Fig 4).
TEST(Classify, CoexistingAttractorsAndTheHalfFrequencyOfZigzag2) {
  const auto drift = classifyFile("gravity/coexistence.toml");
  const auto z1 = classifyFile("gravity/coexistence.toml", {"initial.v=[0.6,-0.6]"});
  const auto z2 = classifyFile("gravity/coexistence.toml", {"initial.v=[0.1,-1.0]"});
  EXPECT_EQ(drift.motion, Motion::kCircularDrift);
  ASSERT_EQ(z1.motion, Motion::kZigzag1);
  ASSERT_EQ(z2.motion, Motion::kZigzag2);
  EXPECT_NEAR(*z2.omega / *z1.omega, 0.5, 0.1);
}

// kappa = 0.75, gamma = 3, small g: circular-drift at eta near -0.05 pi (Fig 5).
TEST(Classify, DriftAngleOfTheCircularDriftMotion) {
  const auto c = classifyFile("gravity/circular_drift_kappa075.toml");
  ASSERT_EQ(c.motion, Motion::kCircularDrift);
  ASSERT_TRUE(c.eta);
  EXPECT_NEAR(*c.eta / M_PI, -0.05, 0.01);
}

TEST(Classify, StraightFallingAtLargeG) {
  const auto c = classifyFile("gravity/straight_falling.toml", {"model.g=2.0"});
  EXPECT_EQ(c.motion, Motion::kStraight);
  EXPECT_NEAR(*c.phi, 1.5 * M_PI, 1e-9);
  EXPECT_EQ(*c.elongation, "perpendicular");
}

// Electric, kappa = 0.5, gamma = 3 (Figs 6 and 7), and the elongation flip at h*.
TEST(Classify, ElectricLikeForceAtThePapersPoints) {
  EXPECT_EQ(classifyFile("electric/zigzag1.toml", {"model.h=1.3"}).motion, Motion::kStraight);
  EXPECT_EQ(classifyFile("electric/zigzag1.toml", {"model.h=0.6"}).motion, Motion::kZigzag1);
  EXPECT_EQ(classifyFile("electric/zigzag2.toml", {"model.h=0.5"}).motion, Motion::kZigzag2);
  EXPECT_EQ(classifyFile("electric/circular.toml", {"model.h=0.3"}).motion, Motion::kCircular);
  const auto below = classifyFile("electric/straight.toml", {"model.h=1.4"});
  const auto above = classifyFile("electric/straight.toml", {"model.h=1.6"});  // h* = 1.5
  ASSERT_EQ(below.motion, Motion::kStraight);
  ASSERT_EQ(above.motion, Motion::kStraight);
  EXPECT_EQ(*below.elongation, "perpendicular");
  EXPECT_EQ(*above.elongation, "parallel");
}

// Both sides of the analytic lines: the Hopf lines g* and h_H, the pitchfork h_p.
TEST(Classify, BothSidesOfTheAnalyticLines) {
  model::Parameters p;
  p.gamma = 3.0;
  p.kappa = 0.75;
  const double gStar = analysis::hopfForceGravity(p);
  auto at = [](double x) { return std::to_string(x); };
  EXPECT_EQ(classifyFile("gravity/circular_drift_kappa075.toml",
                         {("model.g=" + at(0.95 * gStar)).c_str()})
                .motion,
            Motion::kZigzag1);
  EXPECT_EQ(classifyFile("gravity/circular_drift_kappa075.toml",
                         {("model.g=" + at(1.05 * gStar)).c_str()})
                .motion,
            Motion::kStraight);
  p.kappa = 0.5;
  const double hH = analysis::hopfForceElectric(p);  // 1.125
  EXPECT_EQ(classifyFile("electric/zigzag1.toml", {("model.h=" + at(0.9 * hH)).c_str()}).motion,
            Motion::kZigzag1);
  EXPECT_EQ(classifyFile("electric/zigzag1.toml", {("model.h=" + at(1.1 * hH)).c_str()}).motion,
            Motion::kStraight);
  // gamma = -0.5: h_p = 0.5.
  EXPECT_EQ(classifyFile("free/motionless.toml", {"model.h=0.4"}).motion, Motion::kMotionless);
  const auto moving = classifyFile("free/motionless.toml", {"model.h=0.6", "time.transient=3000"});
  EXPECT_EQ(moving.motion, Motion::kStraight);
  p.gamma = -0.5;
  p.h = 0.6;
  EXPECT_NEAR(*moving.vMean, analysis::pitchforkSpeed(p), 1e-6);
}

// The reduced two-variable equations (Fig 10): a saddle-homoclinic bifurcation
// between g = 0.245132 (circular-drift) and 0.245133 (zigzag-1).
TEST(Classify, SaddleHomoclinicBifurcationOfTheReducedEquations) {
  auto run = [](const char* g) {
    return classifyFile(
               "gravity/circular_drift_kappa075.toml",
               {"model.equations=\"reduced\"", g, "time.transient=1500", "time.duration=500"})
        .motion;
  };
  EXPECT_EQ(run("model.g=0.245132"), Motion::kCircularDrift);
  EXPECT_EQ(run("model.g=0.245133"), Motion::kZigzag1);
}

TEST(Classify, JsonHasEveryFieldOfTheSpec) {
  const std::string json = output::classificationJson(classifyFile("gravity/zigzag1.toml"));
  for (const char* key : {"motion", "periodic", "period", "omega", "omega0", "omega_over_omega0",
                          "v_mean", "s_mean", "eta", "phi", "psi", "elongation"}) {
    EXPECT_NE(json.find("\"" + std::string(key) + "\": "), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"motion\": \"zigzag-1\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"eta\": null"), std::string::npos) << json;
}

}  // namespace
}  // namespace spp::pipeline

namespace spp::pipeline {
namespace {

// Fig 10: the reduced equations' saddle-homoclinic threshold at gamma = 3,
// kappa = 0.75 lies between g = 0.245132 (circular-drift) and 0.245133
// (zigzag-1); the full model just below it mixes the two.
TEST(ShippedScenes, Fig10ScenesSitOnEitherSideOfTheSaddleHomoclinicThreshold) {
  const std::string paper = std::string(SPP_SOURCE_DIR) + "/scenes/paper/";
  const auto motionOf = [&](const char* name) {
    return classifyRun(scene::loadScene(paper + name).run).motion;
  };
  EXPECT_EQ(motionOf("fig10c_reduced_g0245132.toml"), analysis::Motion::kCircularDrift);
  EXPECT_EQ(motionOf("fig10d_reduced_g0245133.toml"), analysis::Motion::kZigzag1);
  EXPECT_EQ(motionOf("fig10a_full_g0232.toml"), analysis::Motion::kUnclassified);
}

}  // namespace
}  // namespace spp::pipeline
