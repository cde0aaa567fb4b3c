#include "model/reduced_model.h"

#include <cmath>

#include "model/cubic.h"
#include "model/full_model.h"

namespace spp::model {
namespace {

// dphi/dt and dpsi/dt from eqs (1.4) and (1.8) with v and s given.
// The force terms are added only where a force is on, so that no force with
// v = 0 (the motionless branch, eq 3-2.7) stays finite.
Eigen::Vector2d angularFlow(const Parameters& p, const ForceTerms& forces, double phi, double psi,
                            double v, double s) {
  const double sin2psi = std::sin(2.0 * psi);
  double dphi = -0.5 * p.a * s * sin2psi;
  double dpsi = -(p.b * v * v - p.a * s * s) / (2.0 * s) * sin2psi;
  if (forces.onVelocity) {
    // The force across v turns it, and with it psi = theta - phi the other way.
    const double pull = forces.force[1] / v * std::cos(phi) - forces.force[0] / v * std::sin(phi);
    dphi += pull;
    dpsi -= pull;
  }
  if (forces.onDeformation) {
    // The tensor turns the long axis: -(Q11 sin 2theta - Q12 cos 2theta) / s.
    const double twoTheta = 2.0 * (phi + psi);
    dpsi -= forces.tensor[0] / s * std::sin(twoTheta) - forces.tensor[1] / s * std::cos(twoTheta);
  }
  return {dphi, dpsi};
}

// -F.(cos phi, sin phi): twice the q of the cubic (g sin phi under gravity).
double radialPull(const ForceTerms& forces, double phi) {
  return -(forces.force[0] * std::cos(phi) + forces.force[1] * std::sin(phi));
}

// 2 (Q11 cos 2theta + Q12 sin 2theta): what the tensor adds to ds/dt.
double tensorDrive(const ForceTerms& forces, double theta) {
  return 2.0 *
         (forces.tensor[0] * std::cos(2.0 * theta) + forces.tensor[1] * std::sin(2.0 * theta));
}

bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

}  // namespace

ReducedModel::ReducedModel(const Parameters& p)
    : p_(p), forces_(forceTerms(p)), couplingB_(couplingB(p)) {}

SlavedMagnitudes ReducedModel::magnitudes(double phi, double psi) const {
  const double c = std::cos(2.0 * psi);
  const double drive = tensorDrive(forces_, phi + psi);
  const double denominator = 1.0 + couplingB_ * c * c;
  // Gamma of eq (3-2.101): gamma - (h/b) B cos 2(phi+psi) cos 2psi, for any tensor.
  const double bigGamma = p_.gamma - p_.a * drive / (2.0 * p_.kappa) * c;
  const double v = largestNonNegativeRoot(bigGamma / (3.0 * denominator),
                                          radialPull(forces_, phi) / (2.0 * denominator));
  return {v, (p_.b * v * v * c + drive) / p_.kappa};
}

Eigen::Vector2d ReducedModel::flow(double phi, double psi) const {
  const SlavedMagnitudes m = magnitudes(phi, psi);
  return angularFlow(p_, forces_, phi, psi, m.v, m.s);
}

void ReducedModel::derivative(const State& y, State& dydt) const {
  const double phi = y[kPhi], psi = y[kPsi];
  const SlavedMagnitudes m = magnitudes(phi, psi);
  const Eigen::Vector2d f = angularFlow(p_, forces_, phi, psi, m.v, m.s);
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
  return largestNonNegativeRoot(p, 0.5 * radialPull(forces_, phi));
}

Eigen::Vector3d ReducedSModel::flow(double phi, double psi, double s) const {
  return flowAt(phi, psi, s, speed(phi, psi, s));
}

Eigen::Vector3d ReducedSModel::flowAt(double phi, double psi, double s, double v) const {
  const Eigen::Vector2d f = angularFlow(p_, forces_, phi, psi, v, s);
  const double ds =
      -p_.kappa * s + p_.b * v * v * std::cos(2.0 * psi) + tensorDrive(forces_, phi + psi);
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
