#pragma once

#include "analysis/motion_classifier.h"
#include "scene/scene.h"

namespace spp::pipeline {

// `spp classify`: runs the scene, samples [transient, transient + duration]
// every 0.01 and names the attractor. While the orbit has not settled (near a
// Hopf line an oscillation decays over 25 / |Re lambda| or more), the
// transient is doubled, up to `timeLimit` time units in all; then the motion
// is unclassified. Throws SimulationFailure.
// With `endState`, the state at the end of the run is stored there (to
// continue a branch from it).
analysis::Classification classifyScene(const scene::Scene& scene, double timeLimit = 20000.0,
                                       scene::InitialConditions* endState = nullptr);

}  // namespace spp::pipeline
