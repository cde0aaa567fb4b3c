#pragma once

#include <string>

#include "frame/frame.h"
#include "model/parameters.h"
#include "simulation/run_spec.h"

namespace spp::frame {

// What the labels of a figure or an animation say about the run.
struct RunCaption {
  std::string title;
  model::Parameters parameters;
  simulation::Equations equations = simulation::Equations::kFull;
};

// "γ = 3    κ = 0.2    g = 1.2": gamma and kappa, every other number of the
// model where it is not its default (a and b where not the paper's, a force
// where it is on), and the equations where not the full model.
std::string parameterLine(const RunCaption& caption);

// "t = 520.00", right-aligned at `at`: a clock that does not jitter.
Label timeLabel(double t, const Vec2& at, double sizePx);

}  // namespace spp::frame
