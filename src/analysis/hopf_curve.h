#pragma once

#include <string>
#include <vector>

#include "analysis/equilibrium_continuation.h"
#include "analysis/two_parameter.h"
#include "model/full_model.h"
#include "model/parameter_info.h"

// Two-parameter continuation of a Hopf point of the full model's
// equilibria: the line in (p, q) where a complex pair of J's eigenvalues is
// on the imaginary axis (the paper's g*(gamma), Eq. 48, for the straight
// fall). Unknowns (v1, v2, S11, S12, p, q); equations F = 0 and Re mu = 0,
// mu the pair nearest the imaginary axis (its derivatives by central
// differences: the residual, not they, sets where the line is), followed by
// pseudo-arclength as analysis/arclength.h does.
namespace spp::analysis {

struct HopfLinePoint {
  double param = 0.0, param2 = 0.0;
  model::FullModel::Core state = model::FullModel::Core::Zero();
  double omega = 0.0;  // the pair's imaginary part
};

struct HopfLine {
  std::vector<HopfLinePoint> points;
  std::string stop;
};

// From the Hopf point (hopfState at `parameter` = hopfValue, base's other
// numbers) until `param2` reaches settings.to. Throws std::invalid_argument
// where the point has no complex pair or is not a Hopf point to the
// tolerance.
HopfLine continueHopfLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const model::ParameterInfo& param2,
                          const model::FullModel::Core& hopfState, double hopfValue,
                          const ContinuationSettings& settings);

// A fold of equilibria (a real eigenvalue of J at 0) followed likewise, the
// test function det J: the line "fold". Throws std::invalid_argument where
// the point is not a fold to the tolerance.
SpecialLine continueFoldLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                             const model::ParameterInfo& param2,
                             const model::FullModel::Core& state, double value,
                             const ContinuationSettings& settings);

}  // namespace spp::analysis
