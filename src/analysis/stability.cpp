#include "analysis/stability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "analysis/analytic.h"

namespace spp::analysis {

std::optional<FullModel::Core> solveFixedPoint(const FullModel& model, FullModel::Core x) {
  // Quadratic convergence takes any reasonable guess to 1e-14 in a handful of
  // steps; 50 is a bound, not an expectation.
  for (int i = 0; i < 50; ++i) {
    const FullModel::Core f = model.coreDerivative(x);
    if (f.norm() < 1e-14) return x;
    const Eigen::FullPivLU<FullModel::Jacobian> lu(model.jacobian(x));
    if (!lu.isInvertible()) return std::nullopt;
    x -= lu.solve(f);
    if (!x.allFinite()) return std::nullopt;
  }
  return model.coreDerivative(x).norm() < 1e-12 ? std::optional(x) : std::nullopt;
}

std::optional<FullModel::Core> fallingState(const FullModel& model) {
  const model::Parameters& p = model.parameters();
  const double v = fallingSpeed(p);
  if (!(v > 0.0)) return std::nullopt;
  // dS11/dt = 0 with v = (0, -v): S11 = -b v^2 / (2 kappa).
  return solveFixedPoint(model, FullModel::Core(0.0, -v, -p.b * v * v / (2.0 * p.kappa), 0.0));
}

std::optional<FullModel::Core> electricStraightState(const FullModel& model) {
  const model::Parameters& p = model.parameters();
  // dv1/dt = 0 and dS11/dt = 0 along E: (1 + B) v^2 = gamma - a h / (2 kappa),
  // S11 = (b v^2 + h) / (2 kappa); the same v as v_pf of eq (3-2.20).
  const double v2 = (p.gamma - p.a * p.h / (2.0 * p.kappa)) / (1.0 + model::couplingB(p));
  if (!(v2 > 0.0)) return std::nullopt;
  const double v = std::sqrt(v2);
  return solveFixedPoint(model, FullModel::Core(v, 0.0, (p.b * v2 + p.h) / (2.0 * p.kappa), 0.0));
}

FullModel::Core motionlessState(const FullModel& model) {
  const model::Parameters& p = model.parameters();
  return FullModel::Core(0.0, 0.0, p.h / (2.0 * p.kappa), 0.0);
}

Eigen::Vector4cd eigenvalues(const FullModel& model, const FullModel::Core& point) {
  return Eigen::EigenSolver<FullModel::Jacobian>(model.jacobian(point), false).eigenvalues();
}

double leadingGrowthRate(const FullModel& model, const FullModel::Core& point) {
  return eigenvalues(model, point).real().maxCoeff();
}

}  // namespace spp::analysis
