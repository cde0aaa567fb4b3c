#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "model/forces.h"
#include "model/parameter_info.h"

namespace spp::model {

// The coefficients of eqs (1.1)-(1.2) that are not forces, in the order the
// scene format lists them.
inline constexpr std::array<ParameterInfo, 4> kCoefficients{{
    {.key = "gamma",
     .symbol = "\u03b3",
     .member = &Parameters::gamma,
     .range = kCoefficientRange,
     .required = true,
     .alwaysInCaption = true,
     .doc = "γ, the self-propulsion."},
    {.key = "kappa",
     .symbol = "\u03ba",
     .member = &Parameters::kappa,
     .range = {0.0, 100.0, true, "the paper's coefficients are of order one",
               "the deformation relaxes"},
     .required = true,
     .alwaysInCaption = true,
     .doc = "κ, the relaxation rate of the deformation."},
    {.key = "a",
     .symbol = "a",
     .member = &Parameters::a,
     .range = kCoefficientRange,
     .doc = "a, the coupling of the deformation into the velocity."},
    {.key = "b",
     .symbol = "b",
     .member = &Parameters::b,
     .range = kCoefficientRange,
     .doc = "b, the coupling of the velocity into the deformation."},
}};

// Every number of the model: the coefficients, then each force's strength in
// kForces' order. This is the one list that scene keys, ranges, run records,
// sweep axes and the MPI wire are read from.
inline constexpr auto kModelParameters = [] {
  std::array<ParameterInfo, kCoefficients.size() + kForces.size()> all{};
  std::size_t i = 0;
  for (const ParameterInfo& c : kCoefficients) all[i++] = c;
  for (const ForceField* f : kForces) all[i++] = f->strength;
  return all;
}();

// The description of `key` ("gamma", not "model.gamma"), or nothing.
inline const ParameterInfo* findParameter(std::string_view key) {
  for (const ParameterInfo& p : kModelParameters) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

}  // namespace spp::model
