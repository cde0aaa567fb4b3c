#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace spp::integrate {

// The integration could not go on: the state stopped being finite, ran away,
// or the adaptive step collapsed. Carries the time and the last state so that
// the user is told where it happened (exit code 3).
class NumericalFailure : public std::runtime_error {
 public:
  NumericalFailure(const std::string& what, double t, std::vector<double> state)
      : std::runtime_error(what), t_(t), state_(std::move(state)) {}
  double time() const { return t_; }
  const std::vector<double>& state() const { return state_; }

 private:
  double t_;
  std::vector<double> state_;
};

template <class State>
std::vector<double> toVector(const State& y) {
  return std::vector<double>(y.data(), y.data() + y.size());
}

}  // namespace spp::integrate
