#include "model/reduced_model.h"

#include <cmath>

#include "model/cubic.h"
#include "model/full_model.h"

namespace spp::model {
namespace {

// dphi/dt and dpsi/dt from eqs (1.4) and (1.8) with v and s given.
// The force terms are added only where the force is on, so that g = 0 with
// v = 0 (the motionless branch, eq 3-2.7) stays finite.
Eigen::Vector2d angularFlow(const Parameters& p, double phi, double psi, double v, double s) {
  const double sin2psi = std::sin(2.0 * psi);
  double dphi = -0.5 * p.a * s * sin2psi;
  double dpsi = -(p.b * v * v - p.a * s * s) / (2.0 * s) * sin2psi;
  if (p.g != 0.0) {
    const double pull = p.g / v * std::cos(phi);
    dphi -= pull;
    dpsi += pull;
  }
  if (p.h != 0.0) dpsi -= p.h / (2.0 * s) * std::sin(2.0 * (phi + psi));
  return {dphi, dpsi};
}

bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

}  // namespace

ReducedModel::ReducedModel(const Parameters& p) : p_(p), couplingB_(couplingB(p)) {}

SlavedMagnitudes ReducedModel::magnitudes(double phi, double psi) const {
  const double c = std::cos(2.0 * psi);
  const double e = std::cos(2.0 * (phi + psi));
  const double denominator = 1.0 + couplingB_ * c * c;
  // Gamma of eq (3-2.101): gamma - (h/b) B cos 2(phi+psi) cos 2psi.
  const double bigGamma = p_.gamma - p_.a * p_.h / (2.0 * p_.kappa) * c * e;
  const double v = largestNonNegativeRoot(bigGamma / (3.0 * denominator),
                                          p_.g * std::sin(phi) / (2.0 * denominator));
  return {v, (p_.b * v * v * c + p_.h * e) / p_.kappa};
}

Eigen::Vector2d ReducedModel::flow(double phi, double psi) const {
  const SlavedMagnitudes m = magnitudes(phi, psi);
  return angularFlow(p_, phi, psi, m.v, m.s);
}

void ReducedModel::derivative(const State& y, State& dydt) const {
  const double phi = y[kPhi], psi = y[kPsi];
  const SlavedMagnitudes m = magnitudes(phi, psi);
  const Eigen::Vector2d f = angularFlow(p_, phi, psi, m.v, m.s);
  dydt[kX] = m.v * std::cos(phi);
  dydt[kY] = m.v * std::sin(phi);
  dydt[kPhi] = f[0];
  dydt[kPsi] = f[1];
}

bool ReducedModel::isRegular(const State& y) {
  return allFinite(y.data(), kDim) && std::abs(y[kPhi]) < FullModel::kRunaway &&
         std::abs(y[kPsi]) < FullModel::kRunaway;
}

double ReducedSModel::speed(double phi, double psi, double s) const {
  const double p = (p_.gamma - 0.5 * p_.a * s * std::cos(2.0 * psi)) / 3.0;
  return largestNonNegativeRoot(p, 0.5 * p_.g * std::sin(phi));
}

Eigen::Vector3d ReducedSModel::flow(double phi, double psi, double s) const {
  return flowAt(phi, psi, s, speed(phi, psi, s));
}

Eigen::Vector3d ReducedSModel::flowAt(double phi, double psi, double s, double v) const {
  const Eigen::Vector2d f = angularFlow(p_, phi, psi, v, s);
  const double ds =
      -p_.kappa * s + p_.b * v * v * std::cos(2.0 * psi) + p_.h * std::cos(2.0 * (phi + psi));
  return {f[0], f[1], ds};
}

void ReducedSModel::derivative(const State& y, State& dydt) const {
  const double phi = y[kPhi], psi = y[kPsi], s = y[kS];
  const double v = speed(phi, psi, s);
  const Eigen::Vector3d f = flowAt(phi, psi, s, v);
  dydt[kX] = v * std::cos(phi);
  dydt[kY] = v * std::sin(phi);
  dydt[kPhi] = f[0];
  dydt[kPsi] = f[1];
  dydt[kS] = f[2];
}

bool ReducedSModel::isRegular(const State& y) {
  return allFinite(y.data(), kDim) && std::abs(y[kS]) < FullModel::kRunaway &&
         std::abs(y[kPhi]) < FullModel::kRunaway;
}

}  // namespace spp::model
