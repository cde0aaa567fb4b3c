#pragma once

#include "model/force_field.h"

namespace spp::model {

// The gravity-like force (0, -g) of eq (1.1), sections 3-1 and 6.
inline constexpr ForceField kGravityForce{
    .strength = {.key = "g",
                 .symbol = "g",
                 .member = &Parameters::g,
                 .range = kCoefficientRange,
                 .doc = "g, the gravity-like force (0, −g) on v."},
    .name = "gravity-like force g",
    .fieldSymbol = "g",
    .force = {0.0, -1.0},
    .tensor = {0.0, 0.0},
    .straightMotion = "straight-falling",
};

}  // namespace spp::model
