#pragma once

// Tolerances in one place, each with its reason.
namespace spp::test {

// Round-off of a handful of double operations on O(1) values.
inline constexpr double kRoundOff = 1e-12;
// The bar for reaching an analytic attractor by integration.
inline constexpr double kAnalytic = 1e-6;
// Bisection width for bifurcation points: far below kAnalytic.
inline constexpr double kBisection = 1e-10;

}  // namespace spp::test
