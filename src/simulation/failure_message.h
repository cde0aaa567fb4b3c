#pragma once

#include <sstream>
#include <string>

#include "integrate/numerical_failure.h"
#include "simulation/run.h"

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

// The SimulationFailure of a NumericalFailure: its message, time and state.
template <class Model>
SimulationFailure simulationFailure(const integrate::NumericalFailure& f,
                                    const std::string& hint = "") {
  SimulationFailure::State state;
  for (std::size_t i = 0; i < f.state().size(); ++i) {
    state.emplace_back(std::string(Model::kNames[i]), f.state()[i]);
  }
  return SimulationFailure(describeFailure<Model>(f) + hint, f.time(), std::move(state));
}

}  // namespace spp::simulation
