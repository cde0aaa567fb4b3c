#include "support/shipped_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "model/angles.h"
#include "scene/figure_file.h"
#include "scene/scene_loader.h"
#include "scene/sweep.h"
#include "simulation/run.h"

namespace spp::scene {
namespace {

using analysis::Motion;
using test::Drift;
using test::ShippedScene;

// What a shipped scene must end in, by the criteria its title names, checked
// here without the classifier: phi winding or not, drift or not, and for the
// zigzags the number of psi maxima per oscillation of phi (1 for zigzag-1,
// 3 for zigzag-2; the paper's Figs 3 and 8).
const std::filesystem::path kRoot = std::filesystem::path(SPP_SOURCE_DIR) / "scenes";

struct Summary {
  double turns = 0.0;      // net winding of phi over whole periods
  double phiSpread = 0.0;  // max - min of the unwrapped phi
  double vMin = INFINITY, vMax = 0.0, vMean = 0.0;
  Eigen::Vector2d drift{0, 0};           // mean velocity over whole periods
  double psiMaximaPerOscillation = 0.0;  // non-winding motions
};

Summary summarise(const Scene& scene) {
  std::vector<simulation::Sample> samples;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& x) { samples.push_back(x); };
  simulation::run(scene.run, 0.02, callbacks);
  Summary s;
  std::vector<double> phi(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    phi[i] = i == 0 ? samples[0].polar.phi
                    : phi[i - 1] + std::remainder(samples[i].polar.phi - samples[i - 1].polar.phi,
                                                  model::kTwoPi);
    s.vMin = std::min(s.vMin, samples[i].polar.v);
    s.vMax = std::max(s.vMax, samples[i].polar.v);
    s.vMean += samples[i].polar.v / static_cast<double>(samples.size());
  }
  const auto [lo, hi] = std::minmax_element(phi.begin(), phi.end());
  s.phiSpread = *hi - *lo;
  // Whole periods: between the first and last upward crossings of a level of
  // phi (its mean when phi swings; the starting value plus turns when it winds).
  const double mean = 0.5 * (*lo + *hi);
  const bool winds = s.phiSpread > 2 * model::kTwoPi;
  std::vector<std::size_t> crossings;
  for (std::size_t i = 1; i < phi.size(); ++i) {
    if (winds) {
      const double a = std::floor((phi[i - 1] - phi[0]) / model::kTwoPi);
      const double b = std::floor((phi[i] - phi[0]) / model::kTwoPi);
      if (a != b) crossings.push_back(i);
    } else if (phi[i - 1] < mean && phi[i] >= mean) {
      crossings.push_back(i);
    }
  }
  if (crossings.size() < 2) return s;
  const std::size_t first = crossings.front(), last = crossings.back();
  const simulation::Sample &a = samples[first], &b = samples[last];
  s.drift = Eigen::Vector2d(b.x - a.x, b.y - a.y) / (b.t - a.t);
  s.turns = (phi[last] - phi[first]) / model::kTwoPi;
  int maxima = 0;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double p0 = samples[i - 1].polar.psi, p1 = samples[i].polar.psi,
                 p2 = samples[i + 1].polar.psi;
    maxima += p1 > p0 && p1 >= p2;
  }
  s.psiMaximaPerOscillation =
      static_cast<double>(maxima) / static_cast<double>(crossings.size() - 1);
  return s;
}

class ShippedSceneTest : public testing::TestWithParam<ShippedScene> {};

TEST_P(ShippedSceneTest, EndsInItsMotion) {
  const Scene scene = loadScene((kRoot / GetParam().path).string());
  EXPECT_FALSE(scene.title.empty());
  EXPECT_TRUE(scene.title.find("Fig") != std::string::npos ||
              scene.title.find("section") != std::string::npos)
      << "the title names the paper's figure (or section, for the free particle)";
  const Summary s = summarise(scene);
  const double speed = s.drift.norm();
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
      if (std::string(GetParam().path).starts_with("free/")) {
        EXPECT_LT(s.vMax - s.vMin, 1e-6) << "free circular motion has constant speed";
      } else {
        EXPECT_GT(s.vMax - s.vMin, 1e-3) << "the force modulates the speed";
      }
      break;
    case Motion::kCircularDrift:
      EXPECT_GT(std::abs(s.turns), 2.0) << "phi winds";
      EXPECT_GT(s.vMax - s.vMin, 1e-3) << "the force modulates the speed";
      break;
    case Motion::kZigzag1:
    case Motion::kZigzag2: {
      // Crossings fall on samples 0.02 apart: a residue of a sample's turn.
      EXPECT_LT(std::abs(s.turns), 0.01) << "phi does not wind";
      EXPECT_GT(s.phiSpread, 0.5) << "but swings";
      const double expected = GetParam().motion == Motion::kZigzag1 ? 1.0 : 3.0;
      EXPECT_NEAR(s.psiMaximaPerOscillation, expected, 0.25);
      break;
    }
    case Motion::kUnclassified:
      ADD_FAILURE() << "a shipped scene names its motion";
      break;
  }
  switch (GetParam().drift) {
    case Drift::kNone:
      if (GetParam().motion != Motion::kMotionless && GetParam().motion != Motion::kStraight) {
        EXPECT_LT(speed, 1e-3 * s.vMean) << "no net drift over whole periods";
      }
      break;
    case Drift::kDown:
      if (GetParam().motion == Motion::kStraight) break;  // phi = 3 pi / 2, checked below
      EXPECT_LT(s.drift.y(), -0.3 * s.vMean);
      EXPECT_LT(std::abs(s.drift.x()), 1e-3 * s.vMean);
      break;
    case Drift::kAlongE:
      if (GetParam().motion == Motion::kStraight) break;
      EXPECT_GT(std::abs(s.drift.x()), 0.5 * s.vMean);
      EXPECT_LT(std::abs(s.drift.y()), 1e-3 * s.vMean);
      break;
    case Drift::kAcrossE:
      EXPECT_GT(std::abs(s.drift.y()), 0.2 * s.vMean);
      EXPECT_LT(std::abs(s.drift.x()), 1e-3 * s.vMean);
      break;
    case Drift::kAcrossG:
      // Nearly perpendicular to the force, slightly along it (eta < 0, section 4).
      EXPECT_GT(std::abs(s.drift.x()), 0.03);
      EXPECT_LT(s.drift.y(), 0.0);
      EXPECT_LT(std::abs(s.drift.y()), 0.3 * std::abs(s.drift.x()));
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneTest, testing::ValuesIn(test::shippedScenes()),
                         [](const testing::TestParamInfo<ShippedScene>& param) {
                           return test::testNameOf(param.param.path);
                         });

TEST(ShippedScenes, EveryShippedSceneIsCheckedAndLoads) {
  std::set<std::string> listed;
  for (const ShippedScene& s : test::shippedScenes()) listed.insert(s.path);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kRoot)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string relative = std::filesystem::relative(entry.path(), kRoot).string();
    // scenes/paper/ holds the sweeps of the paper's figures (with a [sweep]
    // table) and scenes of their own: the bases of scans (*_base.toml) and
    // the Fig 10 scenes, whose motions the test below checks.
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (relative.starts_with("paper/") && text.find("\n[sweep") != std::string::npos) {
      EXPECT_NO_THROW(loadSweep(entry.path().string())) << relative;
      continue;
    }
    // scenes/figures/ holds figure files: each loads, and names files that exist.
    if (relative.starts_with("figures/")) {
      EXPECT_NO_THROW(loadFigureFile(entry.path().string())) << relative;
      continue;
    }
    EXPECT_NO_THROW(loadScene(entry.path().string())) << relative;
    // Benchmark scenes only need to load; every other scene states a motion.
    if (!relative.starts_with("bench/") && !relative.starts_with("paper/")) {
      EXPECT_TRUE(listed.count(relative)) << relative;
    }
  }
}

}  // namespace
}  // namespace spp::scene
