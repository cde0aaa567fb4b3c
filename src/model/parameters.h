#pragma once

namespace spp::model {

// Coefficients of eqs (1.1)-(1.2). The paper fixes a = -1, b = -0.5 throughout.
struct Parameters {
  double gamma = 0.0;  // self-propulsion: motionless below 0
  double kappa = 1.0;  // relaxation rate of the deformation, > 0
  double a = -1.0;     // coupling of the deformation into the velocity
  double b = -0.5;     // coupling of the velocity into the deformation
  double g = 0.0;      // gravity-like force (0, -g), eq (1.1)
  double h = 0.0;      // electric-like force, Q = h (E E - |E|^2 I / 2), E = (1, 0)
};

// B = ab / (2 kappa), eq (B).
inline double couplingB(const Parameters& p) { return p.a * p.b / (2.0 * p.kappa); }

}  // namespace spp::model
