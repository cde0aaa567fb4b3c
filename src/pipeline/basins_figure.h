#pragma once

#include <string>
#include <vector>

#include "frame/basins_figure.h"
#include "pipeline/basins.h"
#include "pipeline/figure_output.h"
#include "scene/scene.h"

namespace spp::pipeline {

// `spp basins -o`: the drawn states `starts` in the initial phi-psi plane
// (the full model's through its polar view of v and S), grouped as `basins`
// found them; an attractor's name tells it from another of the same motion
// by its period or direction.
frame::BasinsFigure describeBasins(const scene::Scene& scene,
                                   const std::vector<simulation::InitialState>& starts,
                                   const Basins& basins);

// A journal's column wide: the 2:1 plot and legend rows under it.
FigureShape basinsShape();

void writeBasinsFigure(const frame::BasinsFigure& figure, const std::string& path,
                       const FigureSize& size);

}  // namespace spp::pipeline
