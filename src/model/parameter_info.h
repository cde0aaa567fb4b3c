#pragma once

#include <string_view>

#include "model/parameters.h"
#include "util/range.h"

namespace spp::model {

// One number of eqs (1.1)-(1.2), described once. The scene files, range
// checks, run records, sweep and scan axes, captions, the MPI wire and the
// docs' key tables all read these descriptions (model/parameter_list.h), so
// a new number is one entry and each of them follows.
struct ParameterInfo {
  std::string_view key;     // under [model], in `--set model.<key>` and sweep axes
  std::string_view symbol;  // in captions and axis labels: "γ"
  double Parameters::*member = nullptr;
  util::Range range{};           // unit-free, as every number of the model is
  bool required = false;         // a scene must give it; else Parameters{}'s value
  bool alwaysInCaption = false;  // else shown only where it is not its default
  std::string_view doc;          // one sentence for the docs

  double of(const Parameters& p) const { return p.*member; }
  double& of(Parameters& p) const { return p.*member; }
  double fallback() const { return Parameters{}.*member; }
};

// The paper's coefficients are of order one (a = -1, b = -0.5, gamma and
// kappa below 5, forces below 3); a hundred times that is a typo.
inline constexpr util::Range kCoefficientRange{-100.0, 100.0, false,
                                               "the paper's coefficients are of order one"};

}  // namespace spp::model
