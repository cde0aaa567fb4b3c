#include "analysis/winding_bound.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/angles.h"

namespace spp::analysis {

bool windingPossible(const model::ReducedModel& model) {
  // 32 values of phi: a phi where winding is impossible is a real phi, so a
  // coarse grid only makes the test weaker, never wrong. 128 of psi over the
  // whole [0, pi): the states with s < 0 are those of (psi + pi/2, -s), where
  // F is the same, and the closure of the region s > 0 is covered, which
  // again errs towards true.
  constexpr int kPhiSamples = 32, kPsiSamples = 128;
  bool up = true, down = true;
  std::vector<double> f(kPsiSamples);
  for (int i = 0; i < kPhiSamples; ++i) {
    const double phi = model::kTwoPi * i / kPhiSamples;
    double hi = -INFINITY, lo = INFINITY;
    for (int j = 0; j < kPsiSamples; ++j) {
      f[j] = model.flow(phi, model::kPi * j / kPsiSamples)[0];
      if (!std::isfinite(f[j])) continue;  // no speed: a state no run can pass
      hi = std::max(hi, f[j]);
      lo = std::min(lo, f[j]);
    }
    // Between two samples F exceeds both by at most (dpsi^2 / 8) |F''|, which
    // the second differences measure: a quarter of the largest is the margin, twice
    // what it needs. At the edge of the states with a speed (the cubic's
    // fold, where F turns like a square root) three times the last step.
    double margin = 1e-12;
    for (int j = 0; j < kPsiSamples; ++j) {
      const double before = f[(j + kPsiSamples - 1) % kPsiSamples], at = f[j],
                   after = f[(j + 1) % kPsiSamples];
      if (!std::isfinite(at)) continue;
      if (std::isfinite(before) && std::isfinite(after)) {
        margin = std::max(margin, 0.25 * std::abs(after - 2.0 * at + before));
      } else if (std::isfinite(before) || std::isfinite(after)) {
        margin = std::max(margin, 3.0 * std::abs(at - (std::isfinite(before) ? before : after)));
      } else {
        margin = std::max(margin, std::abs(at));  // a lone sample: no shape to go by
      }
    }
    up = up && hi + margin > 0.0;
    down = down && lo - margin < 0.0;
    if (!up && !down) return false;
  }
  return true;
}

}  // namespace spp::analysis
