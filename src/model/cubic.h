#pragma once

namespace spp::model {

// The largest non-negative root of v^3 - 3 p v + 2 q = 0 (eqs 3-1.21, 3-1.23),
// which fixes the speed in the reduced equations. Returns NaN where the cubic
// has no non-negative root (q > 0 beyond the fold): there the reduction fails.
double largestNonNegativeRoot(double p, double q);

}  // namespace spp::model
