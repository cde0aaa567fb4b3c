#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "model/forces.h"
#include "model/parameters.h"

namespace spp::model {

// The reduced equations of sections 6 and 7, written once for every force:
// F on v (gravity: (0, -g)) and Q on S (electric: (Q11, Q12) = (h/2, 0)).
// Putting dv/dt = 0 in eq (1.3) gives v as the largest non-negative root of
//   v^3 - 3 p v + 2 q = 0,   3 p = gamma - (a/2) s cos 2psi,   2 q = -F.(cos phi, sin phi)
// (g sin phi under gravity), and, for the two-variable equations, ds/dt = 0 in
// eq (1.5) gives, with theta = phi + psi,
//   s = (b v^2 cos 2psi + 2 (Q11 cos 2theta + Q12 sin 2theta)) / kappa
// (h cos 2(phi + psi) under the electric-like force).
// With h = 0 these are exactly eqs (3-1.1)-(3-1.9) and (A1.1)-(A1.7); with g = 0
// exactly eqs (3-2.1)-(3-2.8) and (3-2.31)-(3-2.34) (tests check both against
// the paper's own closed forms). The position follows dx/dt = v (cos phi,
// sin phi), as in eq (A2.1), and does not feed back.

// Speed and deformation that the reduced variables imply.
struct SlavedMagnitudes {
  double v;
  double s;
};

// Two variables (phi, psi); state (x, y, phi, psi).
class ReducedModel {
 public:
  static constexpr int kDim = 4;
  using State = Eigen::Matrix<double, kDim, 1>;
  enum Index { kX = 0, kY, kPhi, kPsi };
  static constexpr std::array<std::string_view, kDim> kNames{"x", "y", "phi", "psi"};

  explicit ReducedModel(const Parameters& p);
  const Parameters& parameters() const { return p_; }

  // v from eq (3-1.21) / (3-2.103), s from eq (3-1.5) / (3-2.102).
  SlavedMagnitudes magnitudes(double phi, double psi) const;
  // (F, G) of eqs (3-1.3)-(3-1.4) and (3-2.3)-(3-2.4).
  Eigen::Vector2d flow(double phi, double psi) const;

  void derivative(const State& y, State& dydt) const;

  static bool isRegular(const State& y);
  // Angles wind and positions drift: their error is measured against 1.
  static constexpr bool isUnbounded(int) { return true; }

 private:
  Parameters p_;
  ForceTerms forces_;
  double couplingB_;
};

// Three variables (phi, psi, s); state (x, y, phi, psi, s).
class ReducedSModel {
 public:
  static constexpr int kDim = 5;
  using State = Eigen::Matrix<double, kDim, 1>;
  enum Index { kX = 0, kY, kPhi, kPsi, kS };
  static constexpr std::array<std::string_view, kDim> kNames{"x", "y", "phi", "psi", "s"};

  explicit ReducedSModel(const Parameters& p) : p_(p), forces_(forceTerms(p)) {}
  const Parameters& parameters() const { return p_; }

  // v from eq (3-1.23) / (3-2.34).
  double speed(double phi, double psi, double s) const;
  // (dphi/dt, dpsi/dt, ds/dt) of eqs (A1.1)-(A1.3) / (3-2.31)-(3-2.33).
  Eigen::Vector3d flow(double phi, double psi, double s) const;

  void derivative(const State& y, State& dydt) const;

  static bool isRegular(const State& y);
  static constexpr bool isUnbounded(int i) { return i != kS; }

 private:
  Parameters p_;
  ForceTerms forces_;
};

}  // namespace spp::model
