#pragma once

#include "model/force_field.h"

namespace spp::model {

// The electric-like force of eq (1.2), sections 3-2 and 7: h (E E - |E|^2 I / 2)
// on S with E = (1, 0), that is (Q11, Q12) = (h / 2, 0). It does not change
// with the sign of E: an axis, not a direction.
inline constexpr ForceField kElectricForce{
    .strength = {.key = "h",
                 .symbol = "h",
                 .member = &Parameters::h,
                 .range = kCoefficientRange,
                 .doc = "h, the strength of the electric-like force h (E E − I/2), E = (1, 0), on "
                        "S."},
    .name = "electric-like field E",
    .fieldSymbol = "E",
    .force = {0.0, 0.0},
    .tensor = {0.5, 0.0},
    .straightMotion = "straight",
};

}  // namespace spp::model
