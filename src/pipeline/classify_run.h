#pragma once

#include <functional>

#include "analysis/motion_classifier.h"
#include "simulation/run.h"
#include "simulation/run_spec.h"

namespace spp::pipeline {

// How long a classification may integrate in all, transients included: near
// a Hopf line an oscillation decays over 25 / |Re lambda| or more, and beyond
// this a state that has not settled is not worth the wait.
inline constexpr double kClassifyTimeLimit = 20000.0;

// Fine enough to place Poincare crossings to ~1e-5 by interpolation.
inline constexpr double kClassifySampling = 0.01;

// classifyRun and classifyEarly read a run's samples through these two, so
// that the early verdict is the same bit for bit.
analysis::TrajectorySample classifierSample(const simulation::Sample& s);
// With `endState`, the state a branch continues from. Position goes back to
// the origin: only the state of motion carries over.
void storeEndState(const simulation::Sample& s, simulation::InitialState* endState);

// `spp classify`: runs the scene, samples [transient, transient + duration]
// every 0.01 and names the attractor. While the orbit has not settled, the
// transient is doubled, up to `timeLimit` time units in all; then the last
// verdict is returned with settled = false (the fixed point a decaying state
// approaches, or unclassified). Throws SimulationFailure.
// With `endState`, the state at the end of the run is stored there (to
// continue a branch from it).
// `onTime` is told the time integrated so far, transients included.
// `sampling`: the time between samples; the classifier's tolerances hold for
// kClassifySampling and for coarser sampling of orbits slow against it.
analysis::Classification classifyRun(const simulation::RunSpec& run,
                                     double timeLimit = kClassifyTimeLimit,
                                     simulation::InitialState* endState = nullptr,
                                     const std::function<void(double)>& onTime = {},
                                     double sampling = kClassifySampling);

}  // namespace spp::pipeline
