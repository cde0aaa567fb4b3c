#include "model/reduced_model.h"

#include <cmath>

#include "model/cubic.h"
#include "model/full_model.h"

namespace spp::model {
namespace {

// The sines and cosines of phi, 2 psi and 2 theta that the flow needs, each
// found once: the flow written with a call per term took twelve, which were
// most of a reduced run's time (the lines of Figs 1(a) and 6 are reduced runs).
// The values are those of the separate calls, so trajectories are unchanged.
struct Angles {
  double cosPhi, sinPhi;
  double cos2Psi, sin2Psi;
  double cos2Theta = 0.0, sin2Theta = 0.0;  // only with a tensor on
};

Angles anglesOf(const ForceTerms& forces, double phi, double psi) {
  Angles t{.cosPhi = std::cos(phi),
           .sinPhi = std::sin(phi),
           .cos2Psi = std::cos(2.0 * psi),
           .sin2Psi = std::sin(2.0 * psi)};
  if (forces.onDeformation) {
    const double twoTheta = 2.0 * (phi + psi);
    t.cos2Theta = std::cos(twoTheta);
    t.sin2Theta = std::sin(twoTheta);
  }
  return t;
}

// dphi/dt and dpsi/dt from eqs (1.4) and (1.8) with v and s given.
// The force terms are added only where a force is on, so that no force with
// v = 0 (the motionless branch, eq 3-2.7) stays finite.
Eigen::Vector2d angularFlow(const Parameters& p, const ForceTerms& forces, const Angles& t,
                            double v, double s) {
  double dphi = -0.5 * p.a * s * t.sin2Psi;
  double dpsi = -(p.b * v * v - p.a * s * s) / (2.0 * s) * t.sin2Psi;
  if (forces.onVelocity) {
    // The force across v turns it, and with it psi = theta - phi the other way.
    const double pull = forces.force[1] / v * t.cosPhi - forces.force[0] / v * t.sinPhi;
    dphi += pull;
    dpsi -= pull;
  }
  if (forces.onDeformation) {
    // The tensor turns the long axis: -(Q11 sin 2theta - Q12 cos 2theta) / s.
    dpsi -= forces.tensor[0] / s * t.sin2Theta - forces.tensor[1] / s * t.cos2Theta;
  }
  return {dphi, dpsi};
}

// -F.(cos phi, sin phi): twice the q of the cubic (g sin phi under gravity).
double radialPull(const ForceTerms& forces, const Angles& t) {
  if (!forces.onVelocity) return 0.0;
  return -(forces.force[0] * t.cosPhi + forces.force[1] * t.sinPhi);
}

// 2 (Q11 cos 2theta + Q12 sin 2theta): what the tensor adds to ds/dt.
double tensorDrive(const ForceTerms& forces, const Angles& t) {
  if (!forces.onDeformation) return 0.0;
  return 2.0 * (forces.tensor[0] * t.cos2Theta + forces.tensor[1] * t.sin2Theta);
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

namespace {

SlavedMagnitudes slaved(const Parameters& p, const ForceTerms& forces, double couplingB,
                        const Angles& t) {
  const double c = t.cos2Psi;
  const double drive = tensorDrive(forces, t);
  const double denominator = 1.0 + couplingB * c * c;
  // Gamma of eq (3-2.101): gamma - (h/b) B cos 2(phi+psi) cos 2psi, for any tensor.
  const double bigGamma = p.gamma - p.a * drive / (2.0 * p.kappa) * c;
  const double v = largestNonNegativeRoot(bigGamma / (3.0 * denominator),
                                          radialPull(forces, t) / (2.0 * denominator));
  return {v, (p.b * v * v * c + drive) / p.kappa};
}

}  // namespace

SlavedMagnitudes ReducedModel::magnitudes(double phi, double psi) const {
  return slaved(p_, forces_, couplingB_, anglesOf(forces_, phi, psi));
}

Eigen::Vector2d ReducedModel::flow(double phi, double psi) const {
  const Angles t = anglesOf(forces_, phi, psi);
  const SlavedMagnitudes m = slaved(p_, forces_, couplingB_, t);
  return angularFlow(p_, forces_, t, m.v, m.s);
}

void ReducedModel::derivative(const State& y, State& dydt) const {
  const Angles t = anglesOf(forces_, y[kPhi], y[kPsi]);
  const SlavedMagnitudes m = slaved(p_, forces_, couplingB_, t);
  const Eigen::Vector2d f = angularFlow(p_, forces_, t, m.v, m.s);
  dydt[kX] = m.v * t.cosPhi;
  dydt[kY] = m.v * t.sinPhi;
  dydt[kPhi] = f[0];
  dydt[kPsi] = f[1];
}

bool ReducedModel::isRegular(const State& y) {
  return allFinite(y.data(), kDim) && std::abs(y[kPhi]) < FullModel::kRunaway &&
         std::abs(y[kPsi]) < FullModel::kRunaway;
}

namespace {

double speedAt(const Parameters& p, const ForceTerms& forces, const Angles& t, double s) {
  const double third = (p.gamma - 0.5 * p.a * s * t.cos2Psi) / 3.0;
  return largestNonNegativeRoot(third, 0.5 * radialPull(forces, t));
}

Eigen::Vector3d flowWith(const Parameters& p, const ForceTerms& forces, const Angles& t, double s,
                         double v) {
  const Eigen::Vector2d f = angularFlow(p, forces, t, v, s);
  const double ds = -p.kappa * s + p.b * v * v * t.cos2Psi + tensorDrive(forces, t);
  return {f[0], f[1], ds};
}

}  // namespace

double ReducedSModel::speed(double phi, double psi, double s) const {
  return speedAt(p_, forces_, anglesOf(forces_, phi, psi), s);
}

Eigen::Vector3d ReducedSModel::flow(double phi, double psi, double s) const {
  const Angles t = anglesOf(forces_, phi, psi);
  return flowWith(p_, forces_, t, s, speedAt(p_, forces_, t, s));
}

void ReducedSModel::derivative(const State& y, State& dydt) const {
  const Angles t = anglesOf(forces_, y[kPhi], y[kPsi]);
  const double s = y[kS];
  const double v = speedAt(p_, forces_, t, s);
  const Eigen::Vector3d f = flowWith(p_, forces_, t, s, v);
  dydt[kX] = v * t.cosPhi;
  dydt[kY] = v * t.sinPhi;
  dydt[kPhi] = f[0];
  dydt[kPsi] = f[1];
  dydt[kS] = f[2];
}

bool ReducedSModel::isRegular(const State& y) {
  return allFinite(y.data(), kDim) && std::abs(y[kS]) < FullModel::kRunaway &&
         std::abs(y[kPhi]) < FullModel::kRunaway;
}

}  // namespace spp::model
