#pragma once

#include "analysis/attractor_watch.h"
#include "analysis/motion_classifier.h"
#include "pipeline/classify_run.h"
#include "simulation/run_spec.h"

namespace spp::pipeline {

// How a classification ended, for measuring the shortcut.
struct EarlyStop {
  bool early = false;  // named from a short window before the transient's end
  analysis::Attractor kind = analysis::Attractor::kFixedPoint;
  double time = 0;         // simulated time integrated, transients included
  int rejected = 0;        // windows after an identification that did not confirm it
  std::int64_t steps = 0;  // accepted steps
};

// classifyRun's verdict, found sooner: the run is watched from t = 0
// (analysis::AttractorWatch) and, once its attractor is identified, named by
// the classifier from a short window that follows (six periods of a closed
// orbit, 10 time units of a fixed point or rotation). The transient becomes a
// ceiling: a run not identified before it, or whose window does not confirm
// the identification (a periodic orbit with the period found, a settled fixed
// point or rotation), goes on exactly as classifyRun goes (the same steps and
// samples, hence the same verdict). A closed orbit's period is the one the
// watch measures between section crossings placed to 1e-12, not the
// window's (placed to 1e-5 by interpolation between samples).
// Runs other than the full equations with dopri5 are classifyRun's.
analysis::Classification classifyEarly(const simulation::RunSpec& run,
                                       double timeLimit = kClassifyTimeLimit,
                                       simulation::InitialState* endState = nullptr,
                                       EarlyStop* how = nullptr);

}  // namespace spp::pipeline
