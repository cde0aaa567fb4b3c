#include "simulation/initial_box.h"

#include <random>

namespace spp::simulation {

std::vector<InitialState> drawInitialStates(const InitialBox& box, Equations equations,
                                            std::int64_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  auto in = [&](const Eigen::Vector2d& range) {
    const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
    return range[0] + (range[1] - range[0]) * u;
  };
  std::vector<InitialState> states;
  states.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    InitialState s;
    if (equations == Equations::kFull) {
      s.v = {in(box.v), in(box.v)};
      s.S = {in(box.S), in(box.S)};
    } else {
      s.phi = in(box.phi);
      s.psi = in(box.psi);
      if (equations == Equations::kReducedS) s.s = in(box.s);
    }
    states.push_back(s);
  }
  return states;
}

}  // namespace spp::simulation
