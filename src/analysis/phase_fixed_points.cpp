#include "analysis/phase_fixed_points.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>

#include "model/angles.h"

namespace spp::analysis {
namespace {

using model::kPi;
using model::kTwoPi;

double torusDistance(double dphi, double dpsi) {
  return std::hypot(std::remainder(dphi, kTwoPi), std::remainder(dpsi, kPi));
}

}  // namespace

std::optional<Eigen::Vector2d> refinePhaseFixedPoint(const model::ReducedModel& m,
                                                     Eigen::Vector2d x) {
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector2d f = m.flow(x[0], x[1]);
    if (!f.allFinite()) return std::nullopt;
    if (f.norm() < 1e-13) return x;
    const Eigen::Matrix2d j = stabilityMatrix(m, x[0], x[1]);
    if (!j.allFinite() || std::abs(j.determinant()) < 1e-14) return std::nullopt;
    Eigen::Vector2d step = j.partialPivLu().solve(f);
    // Damped: a full step across a singular line lands in another basin.
    const double longest = 0.25;
    if (step.norm() > longest) step *= longest / step.norm();
    x -= step;
  }
  const Eigen::Vector2d f = m.flow(x[0], x[1]);
  return f.allFinite() && f.norm() < 1e-10 ? std::optional(x) : std::nullopt;
}

std::string_view toString(Stability s) {
  switch (s) {
    case Stability::kStable:
      return "stable";
    case Stability::kUnstable:
      return "unstable";
    case Stability::kSaddle:
      return "saddle";
    case Stability::kNeutral:
      return "neutral";
  }
  return "?";
}

Eigen::Matrix2d stabilityMatrix(const model::ReducedModel& m, double phi, double psi) {
  const double eps = 1e-6;
  Eigen::Matrix2d l;
  l.col(0) = (m.flow(phi + eps, psi) - m.flow(phi - eps, psi)) / (2 * eps);
  l.col(1) = (m.flow(phi, psi + eps) - m.flow(phi, psi - eps)) / (2 * eps);
  return l;
}

Stability classify(const Eigen::Matrix2d& j, double tolerance) {
  const double det = j.determinant(), trace = j.trace();
  if (det < -tolerance) return Stability::kSaddle;
  if (trace < -tolerance) return Stability::kStable;
  if (trace > tolerance) return Stability::kUnstable;
  return Stability::kNeutral;
}

std::vector<PhaseFixedPoint> findPhaseFixedPoints(const model::ReducedModel& m, int seedsPhi,
                                                  int seedsPsi) {
  std::vector<PhaseFixedPoint> found;
  for (int i = 0; i < seedsPhi; ++i) {
    for (int k = 0; k < seedsPsi; ++k) {
      // Seeds at cell centres, off the symmetry lines where the flow may be singular.
      const Eigen::Vector2d seed((i + 0.5) * kTwoPi / seedsPhi, (k + 0.5) * kPi / seedsPsi);
      const std::optional<Eigen::Vector2d> root = refinePhaseFixedPoint(m, seed);
      if (!root) continue;
      const double phi = model::wrap((*root)[0], kTwoPi), psi = model::wrap((*root)[1], kPi);
      // s >= 0 (section 7): a root with s < 0 is the state (phi, psi + pi/2)
      // written with the wrong sign of s, not a motion of its own.
      if (!(m.magnitudes(phi, psi).s > 0.0)) continue;
      const bool known = std::any_of(found.begin(), found.end(), [&](const PhaseFixedPoint& p) {
        return torusDistance(p.phi - phi, p.psi - psi) < 1e-6;
      });
      if (known) continue;
      PhaseFixedPoint p;
      p.phi = phi;
      p.psi = psi;
      p.jacobian = stabilityMatrix(m, phi, psi);
      p.eigenvalues = Eigen::EigenSolver<Eigen::Matrix2d>(p.jacobian, false).eigenvalues();
      p.stability = classify(p.jacobian);
      found.push_back(p);
    }
  }
  // Round-off can put a root at 2 pi - 1e-15: snap to the grid's exact values
  // where within 1e-9, so the order below does not depend on it.
  for (PhaseFixedPoint& p : found) {
    for (double* x : {&p.phi, &p.psi}) {
      const double q = std::round(*x / (kPi / 4)) * (kPi / 4);
      if (std::abs(*x - q) < 1e-9) *x = q;
    }
    p.phi = model::wrap(p.phi, kTwoPi);
    p.psi = model::wrap(p.psi, kPi);
  }
  std::sort(found.begin(), found.end(), [](const PhaseFixedPoint& a, const PhaseFixedPoint& b) {
    return a.phi != b.phi ? a.phi < b.phi : a.psi < b.psi;
  });
  return found;
}

}  // namespace spp::analysis
