#pragma once

#include <string>

#include "pipeline/basins.h"
#include "simulation/run_spec.h"

namespace spp::pipeline {

// The JSON array of `spp basins`, one attractor a line: motion, period,
// fraction, count, omega_over_omega0, v_mean, eta, elongation, settled and
// initial (its first state, in the variables of `equations`). Ends with a
// newline. The Python module reads the same text, so both say the same.
std::string basinsJson(const Basins& basins, simulation::Equations equations);

}  // namespace spp::pipeline
