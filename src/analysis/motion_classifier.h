#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/parameters.h"

// Names the attractor of a sampled trajectory as the paper does (SPEC.md,
// `spp classify`) and measures it. Pure analysis of samples: running the
// scene, and running it longer when the orbit has not settled, is the caller's.
namespace spp::analysis {

enum class Motion {
  kMotionless,
  kStraight,
  kCircular,
  kCircularDrift,
  kZigzag1,
  kZigzag2,
  kUnclassified,
};
std::string_view toString(Motion m);

// One sample of the attractor: phi and psi as sampled (folded or not).
struct TrajectorySample {
  double t, x, y, v, phi, psi, s;
};

struct Classification {
  Motion motion = Motion::kUnclassified;
  bool periodic = false;
  bool settled = false;          // false: run longer before believing it
  std::optional<double> period;  // in the phi-psi space
  std::optional<double> omega;   // 2 pi / period
  std::optional<double> omega0;  // free circular motion at the same gamma, kappa, a, b
  std::optional<double> vMean;
  std::optional<double> sMean;
  std::optional<double> eta;  // circular-drift: atan2(Ybar, |Xbar|), eqs (A2.1)-(A2.2)
  std::optional<double> phi;  // straight only
  std::optional<double> psi;
  std::optional<std::string> elongation;  // straight: "parallel" or "perpendicular"
  std::string reason;                     // why unclassified or not settled

  // omega / omega0: the frequency against the free circular motion's.
  std::optional<double> omegaRatio() const {
    return omega && omega0 ? std::optional(*omega / *omega0) : std::nullopt;
  }
};

// Samples evenly spaced in time over the analysis window.
Classification classifyTrajectory(const std::vector<TrajectorySample>& samples,
                                  const model::Parameters& parameters);

}  // namespace spp::analysis
