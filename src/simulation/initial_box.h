#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "simulation/run_spec.h"

namespace spp::simulation {

// The box that initial states are drawn from, uniformly, for basins of
// attraction and for sweeps with random initial states: ranges of v1 and v2
// and of S11 and S12 for the full model; of phi, psi (and s) for the reduced
// equations. Each pair is [lo, hi].
struct InitialBox {
  Eigen::Vector2d v{-1.2, 1.2};
  Eigen::Vector2d S{-0.8, 0.8};
  Eigen::Vector2d phi{0.0, 6.283185307179586};
  Eigen::Vector2d psi{0.0, 3.141592653589793};
  Eigen::Vector2d s{0.05, 2.0};
};

// `count` states drawn from the box for runs of these equations, the same for
// a given seed on every machine (a 64-bit Mersenne twister, mapped to [0, 1)
// by its top 53 bits, not by a library's distribution).
std::vector<InitialState> drawInitialStates(const InitialBox& box, Equations equations,
                                            std::int64_t count, std::uint64_t seed);

}  // namespace spp::simulation
