#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/forces.h"
#include "model/parameters.h"

// Names the attractor of a sampled trajectory as the paper does (docs/outputs.md,
// `spp classify`) and measures it. Pure analysis of samples: running the
// scene, and running it longer when the orbit has not settled, is the caller's.
//
// The criteria, in the order they are applied (motion_classifier.cpp states
// each threshold once, with its reason):
//  1. still: v below the still speed over the whole window: motionless.
//  2. fixed direction: phi and psi constant to the angle floor (psi only
//     where the body is not round). With v and s constant too: straight.
//     Otherwise v is still on its way to a fixed point, the motionless state
//     or a straight motion (told apart by fitting d ln v / dt = sigma - c v^2
//     over the window's quarters), settled = false.
//  3. uniform rotation: psi, v, s constant and phi turning at a constant rate:
//     circular (the free particle).
//  4. an oscillation: returns to a Poincare section (each turn of phi when it
//     winds, each upward crossing of phi's mid-range when it swings) repeat in
//     (psi, v, s) to the return tolerance after the fewest returns k. An orbit
//     whose amplitude falls or grows through the window's quarters is not
//     settled: a decay to zero is named after the fixed point it approaches
//     (straight), any other change is unclassified; never a periodic motion.
//  5. the type of a periodic orbit: winding once a period: circular, or
//     circular-drift when the centre moves by more than the drift fraction of
//     the speed; a loop with phi within a range narrower than 2 pi that winds
//     once around a straight (non-saddle) fixed point of the reduced
//     equations: zigzag-1 with one psi maximum a period, zigzag-2 with three.
//     Every other periodic orbit is unclassified with periodic = true.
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
  // false: run longer before believing it. A state still on its way to a
  // fixed point keeps that fixed point's name (motionless or straight) with
  // settled = false; it is never reported as periodic.
  bool settled = false;
  std::optional<double> period;  // in the phi-psi space
  std::optional<double> omega;   // 2 pi / period
  std::optional<double> omega0;  // free circular motion at the same gamma, kappa, a, b
  std::optional<double> vMean;
  std::optional<double> sMean;
  // circular-drift: the drift's angle in the force's frame, eqs (A2.1)-(A2.2):
  // atan2(Ybar, |Xbar|) with Y against the force, X across it
  std::optional<double> eta;
  std::optional<double> phi;  // straight only
  std::optional<double> psi;  // straight only, and only where s > 0
  // straight with s > 0: "parallel" or "perpendicular"; null for a round body
  std::optional<std::string> elongation;
  std::string reason;  // why unclassified or not settled

  // omega / omega0: the frequency against the free circular motion's.
  std::optional<double> omegaRatio() const {
    return omega && omega0 ? std::optional(*omega / *omega0) : std::nullopt;
  }
};

// The drift (X, Y) of circular-drift motion as the angle eta, eqs (A2.1)-(A2.2),
// in the force's own frame: from the axis across the force, positive against
// it, folded by the mirror through the force's line into [-pi/2, pi/2], so
// that mirror-image orbits give one eta. Without a force on v, the frame of
// the tensor field's axis (E = (1, 0): the paper's x).
double driftAngle(double driftX, double driftY, const model::ForceTerms& forces);

// Samples evenly spaced in time over the analysis window.
Classification classifyTrajectory(const std::vector<TrajectorySample>& samples,
                                  const model::Parameters& parameters);
// The same with the forces given (the drift angle is measured in their frame).
Classification classifyTrajectory(const std::vector<TrajectorySample>& samples,
                                  const model::Parameters& parameters,
                                  const model::ForceTerms& forces);

}  // namespace spp::analysis
