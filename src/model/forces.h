#pragma once

#include <array>
#include <span>
#include <vector>

#include "model/electric_force.h"
#include "model/force_field.h"
#include "model/gravity_force.h"

namespace spp::model {

// Every external force spp knows, in the order labels list them. A new force
// is a file like gravity_force.h, its strength in Parameters, and its include
// and entry here; the array's size follows from the entries.
inline constexpr std::array kForces{&kGravityForce, &kElectricForce};

// The sum of the forces at the parameters' strengths: what eqs (1.1)-(1.2) add.
struct ForceTerms {
  double force[2] = {0.0, 0.0};   // on dv/dt
  double tensor[2] = {0.0, 0.0};  // on dS/dt, (Q11, Q12)
  bool onVelocity = false;        // any force on v is on
  bool onDeformation = false;     // any tensor on S is on
};

// `forces`: kForces, or any other list (a test's own force).
inline ForceTerms forceTerms(const Parameters& p,
                             std::span<const ForceField* const> forces = kForces) {
  ForceTerms t;
  for (const ForceField* f : forces) {
    const double strength = f->strengthIn(p);
    if (strength == 0.0) continue;
    for (int i = 0; i < 2; ++i) {
      t.force[i] += strength * f->force[i];
      t.tensor[i] += strength * f->tensor[i];
    }
    t.onVelocity = t.onVelocity || f->actsOnVelocity();
    t.onDeformation = t.onDeformation || f->actsOnDeformation();
  }
  return t;
}

// The forces whose strength is not zero.
inline std::vector<const ForceField*> activeForces(const Parameters& p) {
  std::vector<const ForceField*> out;
  for (const ForceField* f : kForces) {
    if (f->strengthIn(p) != 0.0) out.push_back(f);
  }
  return out;
}

}  // namespace spp::model
