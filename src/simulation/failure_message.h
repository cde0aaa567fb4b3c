#pragma once

#include <sstream>
#include <string>

#include "integrate/numerical_failure.h"

namespace spp::simulation {

// What a SimulationFailure says: the time, what failed, and the state by the
// model's variable names.
template <class Model>
std::string describeFailure(const integrate::NumericalFailure& f) {
  std::ostringstream out;
  out.precision(6);
  out << "numerical failure at t = " << f.time() << ": " << f.what() << " (";
  for (std::size_t i = 0; i < f.state().size(); ++i) {
    out << (i ? ", " : "") << Model::kNames[i] << " = " << f.state()[i];
  }
  out << ")";
  return out.str();
}

}  // namespace spp::simulation
