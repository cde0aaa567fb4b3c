#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "model/angles.h"
#include "scene/scene_loader.h"
#include "simulation/run.h"

namespace spp::scene {
namespace {

// What a shipped scene must end in, by the criteria its title names: phi
// winding or not, drift or not. (The motion classifier will take over.)
enum class Motion { kMotionless, kStraight, kCircular, kZigzagFalling, kZigzagAlongE };

struct ShippedScene {
  const char* path;  // relative to scenes/
  Motion motion;
};

const std::vector<ShippedScene> kScenes = {
    {"free/motionless.toml", Motion::kMotionless},
    {"free/straight.toml", Motion::kStraight},
    {"free/circular.toml", Motion::kCircular},
    {"gravity/zigzag1.toml", Motion::kZigzagFalling},
    {"electric/zigzag1.toml", Motion::kZigzagAlongE},
};

const std::filesystem::path kRoot = std::filesystem::path(SPP_SOURCE_DIR) / "scenes";

struct Summary {
  double turns = 0.0;      // net winding of phi
  double phiSpread = 0.0;  // largest excursion of phi from its first value
  double vMin = INFINITY, vMax = 0.0, vMean = 0.0;
  double driftX = 0.0, driftY = 0.0;  // mean velocity over the window
};

Summary summarise(const Scene& scene) {
  Summary s;
  std::vector<simulation::Sample> samples;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& x) { samples.push_back(x); };
  simulation::run(scene, 0.05, callbacks);
  double unwrapped = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const simulation::Sample& x = samples[i];
    if (i > 0) {
      unwrapped += std::remainder(x.polar.phi - samples[i - 1].polar.phi, model::kTwoPi);
    }
    s.phiSpread = std::max(s.phiSpread, std::abs(unwrapped));
    s.vMin = std::min(s.vMin, x.polar.v);
    s.vMax = std::max(s.vMax, x.polar.v);
    s.vMean += x.polar.v / static_cast<double>(samples.size());
  }
  s.turns = unwrapped / model::kTwoPi;
  const double span = samples.back().t - samples.front().t;
  s.driftX = (samples.back().x - samples.front().x) / span;
  s.driftY = (samples.back().y - samples.front().y) / span;
  return s;
}

void PrintTo(const ShippedScene& s, std::ostream* os) { *os << s.path; }

class ShippedSceneTest : public testing::TestWithParam<ShippedScene> {};

TEST_P(ShippedSceneTest, EndsInItsMotion) {
  const Scene scene = loadScene((kRoot / GetParam().path).string());
  EXPECT_FALSE(scene.title.empty());
  const Summary s = summarise(scene);
  switch (GetParam().motion) {
    case Motion::kMotionless:
      EXPECT_LT(s.vMax, 1e-8);
      break;
    case Motion::kStraight:
      EXPECT_GT(s.vMin, 0.1);
      EXPECT_LT(s.vMax - s.vMin, 1e-6);
      EXPECT_LT(s.phiSpread, 1e-6);
      break;
    case Motion::kCircular:
      EXPECT_GT(std::abs(s.turns), 2.0);
      EXPECT_LT(s.vMax - s.vMin, 1e-6) << "free circular motion has constant speed";
      break;
    case Motion::kZigzagFalling:
      EXPECT_LT(std::abs(s.turns), 0.5) << "phi does not wind";
      EXPECT_GT(s.phiSpread, 0.3) << "but swings";
      EXPECT_LT(s.driftY, -0.5 * s.vMean) << "while falling";
      break;
    case Motion::kZigzagAlongE:
      EXPECT_LT(std::abs(s.turns), 0.5) << "phi does not wind";
      EXPECT_GT(s.phiSpread, 0.3) << "but swings";
      EXPECT_GT(std::abs(s.driftX), 0.5 * s.vMean) << "while moving along E";
      EXPECT_LT(std::abs(s.driftY), 0.05 * s.vMean);
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneTest, testing::ValuesIn(kScenes),
                         [](const testing::TestParamInfo<ShippedScene>& param) {
                           std::string name = param.param.path;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(ShippedScenes, EveryShippedSceneIsCheckedAndLoads) {
  std::set<std::string> listed;
  for (const ShippedScene& s : kScenes) listed.insert(s.path);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kRoot)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string relative = std::filesystem::relative(entry.path(), kRoot).string();
    EXPECT_NO_THROW(loadScene(entry.path().string())) << relative;
    // Benchmark scenes only need to load; every other scene states a motion.
    if (!relative.starts_with("bench/")) {
      EXPECT_TRUE(listed.count(relative)) << relative;
    }
  }
}

}  // namespace
}  // namespace spp::scene
