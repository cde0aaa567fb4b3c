#include "pipeline/classify_run.h"

#include <algorithm>

#include "simulation/run.h"

namespace spp::pipeline {
namespace {

std::vector<analysis::TrajectorySample> window(const simulation::RunSpec& run,
                                               simulation::InitialState* endState,
                                               const std::function<void(double)>& onTime,
                                               double integratedBefore, double sampling) {
  std::vector<analysis::TrajectorySample> samples;
  samples.reserve(static_cast<std::size_t>(run.time.duration / sampling) + 2);
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    samples.push_back(classifierSample(s));
    storeEndState(s, endState);
  };
  if (onTime) callbacks.onProgress = [&](double t) { onTime(integratedBefore + t); };
  simulation::run(run, sampling, callbacks);
  return samples;
}

}  // namespace

analysis::TrajectorySample classifierSample(const simulation::Sample& s) {
  return {.t = s.t,
          .x = s.x,
          .y = s.y,
          .v = s.polar.v,
          .phi = s.polar.phi,
          .psi = s.polar.psi,
          .s = s.polar.s};
}

void storeEndState(const simulation::Sample& s, simulation::InitialState* endState) {
  if (!endState) return;
  endState->v = {s.v1, s.v2};
  endState->S = {s.s11, s.s12};
  endState->phi = s.polar.phi;
  endState->psi = s.polar.psi;
  endState->s = std::max(s.polar.s, 1e-6);
  endState->position = {0.0, 0.0};
}

analysis::Classification classifyRun(const simulation::RunSpec& spec, double timeLimit,
                                     simulation::InitialState* endState,
                                     const std::function<void(double)>& onTime, double sampling) {
  simulation::RunSpec run = spec;
  double integrated = 0;  // by the runs before this one
  while (true) {
    analysis::Classification c = analysis::classifyTrajectory(
        window(run, endState, onTime, integrated, sampling), run.parameters);
    integrated += simulation::endTime(run);
    if (c.settled) return c;
    const double next = std::max(2.0 * run.time.transient, run.time.transient + run.time.duration);
    // At the time limit the last verdict stands, with settled = false: a
    // state still on its way to a fixed point keeps that fixed point's name
    // (motionless or straight), anything else still changing is already
    // unclassified. The classifier never reports an unsettled periodic motion.
    if (next + run.time.duration > timeLimit) return c;
    run.time.transient = next;
  }
}

}  // namespace spp::pipeline
