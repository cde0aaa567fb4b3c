#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/full_model.h"

// Fixed points of the full model's (v, S) equations and their linear stability,
// from the analytic Jacobian.
namespace spp::analysis {

using model::FullModel;

// Newton's method on d(v, S)/dt = 0 from a guess; nullopt if it does not converge.
std::optional<FullModel::Core> solveFixedPoint(const FullModel& model, FullModel::Core guess);

// The straight-falling state under (0, -g): v = (0, -v_f) with v_f from eq (N1.3),
// n along x, polished by Newton's method on the full equations.
std::optional<FullModel::Core> fallingState(const FullModel& model);

// The straight motion along E = (1, 0) under the electric-like force; n is
// parallel to v where S11 > 0 (h > h*), perpendicular where S11 < 0.
std::optional<FullModel::Core> electricStraightState(const FullModel& model);

// The motionless state v = 0, S = Q / kappa.
FullModel::Core motionlessState(const FullModel& model);

// Eigenvalues of the Jacobian at a point.
Eigen::Vector4cd eigenvalues(const FullModel& model, const FullModel::Core& point);

// The largest real part among them: the state is linearly stable where < 0.
double leadingGrowthRate(const FullModel& model, const FullModel::Core& point);

// A root of f in [lo, hi] by bisection to xtol; f(lo) and f(hi) must differ in
// sign. nullopt otherwise.
template <class F>
std::optional<double> bisect(F&& f, double lo, double hi, double xtol) {
  double flo = f(lo);
  const double fhi = f(hi);
  if (!(flo * fhi <= 0.0)) return std::nullopt;
  while (hi - lo > xtol) {
    const double mid = 0.5 * (lo + hi);
    const double fmid = f(mid);
    if ((fmid <= 0.0) == (flo <= 0.0)) {
      lo = mid;
      flo = fmid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace spp::analysis
