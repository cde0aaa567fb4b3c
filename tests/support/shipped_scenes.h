#pragma once

#include <cctype>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/motion_classifier.h"

namespace spp::test {

// Where a shipped scene's centre of mass goes over whole periods.
enum class Drift { kNone, kDown, kAlongE, kAcrossE, kAcrossG };

// A shipped scene of one of the paper's motions: the motion the classifier
// must name, and the drift its trajectory must show.
struct ShippedScene {
  const char* path;  // relative to scenes/
  analysis::Motion motion;
  Drift drift;
};

// Every shipped motion scene, one list for every test that runs them.
inline const std::vector<ShippedScene>& shippedScenes() {
  using analysis::Motion;
  static const std::vector<ShippedScene> scenes = {
      {"free/motionless.toml", Motion::kMotionless, Drift::kNone},
      {"free/straight.toml", Motion::kStraight, Drift::kNone},
      {"free/circular.toml", Motion::kCircular, Drift::kNone},
      {"gravity/straight_falling.toml", Motion::kStraight, Drift::kDown},
      {"gravity/zigzag1.toml", Motion::kZigzag1, Drift::kDown},
      {"gravity/zigzag2.toml", Motion::kZigzag2, Drift::kDown},
      {"gravity/circular_drift.toml", Motion::kCircularDrift, Drift::kAcrossG},
      {"gravity/circular_drift_kappa075.toml", Motion::kCircularDrift, Drift::kAcrossG},
      // Its [initial]; its [portrait] states land on the zigzags (the portrait test).
      {"gravity/coexistence.toml", Motion::kCircularDrift, Drift::kAcrossG},
      {"electric/straight.toml", Motion::kStraight, Drift::kAlongE},
      {"electric/zigzag1.toml", Motion::kZigzag1, Drift::kAlongE},
      {"electric/zigzag2.toml", Motion::kZigzag2, Drift::kAcrossE},
      {"electric/circular.toml", Motion::kCircular, Drift::kNone},
  };
  return scenes;
}

inline std::string shippedScenePath(const std::string& relative) {
  return std::string(SPP_SOURCE_DIR) + "/scenes/" + relative;
}

// "gravity/zigzag1.toml" -> "gravity_zigzag1": a test's name.
inline std::string testNameOf(const std::string& relative) {
  std::string name = relative.substr(0, relative.find('.'));
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

inline void PrintTo(const ShippedScene& s, std::ostream* os) { *os << s.path; }

}  // namespace spp::test
