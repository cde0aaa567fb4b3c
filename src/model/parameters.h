#pragma once

namespace spp::model {

// The numbers of eqs (1.1)-(1.2), with their defaults: a = -1, b = -0.5 as
// the paper fixes them throughout, no force. Each is described (key, symbol,
// range, meaning) once, in model/parameter_list.h.
struct Parameters {
  double gamma = 0.0;
  double kappa = 1.0;
  double a = -1.0;
  double b = -0.5;
  double g = 0.0;
  double h = 0.0;
};

// B = ab / (2 kappa), eq (B).
inline double couplingB(const Parameters& p) { return p.a * p.b / (2.0 * p.kappa); }

}  // namespace spp::model
