#pragma once

#include <string>
#include <vector>

#include "frame/phase_portrait.h"
#include "pipeline/figure_output.h"
#include "scene/scene.h"

namespace spp::pipeline {

// The scene's attractors in the phi-psi plane: one curve from its [initial]
// state and one from each [portrait].initial state, over [transient,
// transient + duration], with the fixed points and the flow of the reduced
// equations of its parameters. Throws SimulationFailure.
frame::PhasePortrait scenePortrait(const scene::Scene& scene);

// `spp portrait`: one plot per scene, as panels (a), (b), ... of one figure.
// The default size of `count` panels: one a journal's column wide, several
// its page, in a grid of panels each about 4:3.
FigureShape portraitShape(std::size_t count);

// The panels' grid: columns and rows for `count` panels.
std::pair<int, int> portraitGrid(std::size_t count);

void writePortraitFigure(const std::vector<scene::Scene>& scenes, const std::string& path,
                         const FigureSize& size);

}  // namespace spp::pipeline
