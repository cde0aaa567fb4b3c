#pragma once

#include <string_view>

#include "model/parameter_info.h"
#include "model/parameters.h"

namespace spp::model {

// A uniform, constant external field, described once: its strength (a
// number of the model, with its key, symbol and range), how it enters
// eqs (1.1)-(1.2), and what the figures call it. A force on v (the
// gravity-like g) acts on the velocity; a tensor on S (the electric-like
// Q = h (E E - I/2)) acts on the deformation. kForces lists them all.
struct ForceField {
  ParameterInfo strength;        // key "g": model.g, and "g = 1.2" in captions
  std::string_view name;         // in the animation's legend: "gravity-like force g"
  std::string_view fieldSymbol;  // the field itself in legends: "g", "E" ("n ⊥ E")
  // At unit strength: the force (F1, F2) added to dv/dt, and the tensor
  // (Q11, Q12) added to dS/dt (Q22 = -Q11, Q21 = Q12: traceless).
  double force[2] = {0.0, 0.0};
  double tensor[2] = {0.0, 0.0};
  // The paper's name for the straight motion under it ("straight-falling").
  std::string_view straightMotion;

  std::string_view key() const { return strength.key; }
  double strengthIn(const Parameters& p) const { return strength.of(p); }
  bool actsOnVelocity() const { return force[0] != 0.0 || force[1] != 0.0; }
  bool actsOnDeformation() const { return tensor[0] != 0.0 || tensor[1] != 0.0; }
};

}  // namespace spp::model
