#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "model/reduced_model.h"

// Fixed points of the two-variable phi-psi equations (sections 6 and 7) and
// their stability: the marks of the paper's phase portraits (Figs 3, 8, 10).
namespace spp::analysis {

enum class Stability { kStable, kUnstable, kSaddle, kNeutral };
std::string_view toString(Stability s);

struct PhaseFixedPoint {
  double phi = 0;                                      // in [0, 2 pi)
  double psi = 0;                                      // in [0, pi)
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();  // L of eq (3-1.10): d(F, G) / d(phi, psi)
  Eigen::Vector2cd eigenvalues = Eigen::Vector2cd::Zero();
  Stability stability = Stability::kNeutral;
};

// The stability matrix by central differences (the flow is smooth away from
// the singular lines s = 0 and v = 0).
Eigen::Matrix2d stabilityMatrix(const model::ReducedModel& model, double phi, double psi);

// Saddle where det L < 0; else stable or unstable by the sign of tr L
// (neutral within `tolerance` of zero, on a Hopf line).
Stability classify(const Eigen::Matrix2d& jacobian, double tolerance = 1e-9);

// Newton's method (damped: a step of at most 0.25) from x; nullopt where it
// leaves the domain or does not converge (|(F, G)| < 1e-10).
std::optional<Eigen::Vector2d> refinePhaseFixedPoint(const model::ReducedModel& model,
                                                     Eigen::Vector2d x);

// Newton's method from a grid of seeds over the torus [0, 2 pi) x [0, pi);
// roots merged modulo the periods; sorted by phi, then psi. Only roots with
// s > 0 are kept, and none where the reduction is undefined (no speed).
std::vector<PhaseFixedPoint> findPhaseFixedPoints(const model::ReducedModel& model,
                                                  int seedsPhi = 32, int seedsPsi = 16);

}  // namespace spp::analysis
