#include "pipeline/early_classify.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "integrate/sample_clock.h"
#include "model/angles.h"
#include "simulation/stepped_run.h"

namespace spp::pipeline {
namespace {

using analysis::Attractor;
using analysis::Classification;
using analysis::Motion;

// The window that names an identified attractor: six periods give the
// classifier a whole period in each quarter and five turns of a winding
// orbit; a fixed point or rotation needs only to be seen standing.
constexpr double kWindowPeriods = 6;
constexpr double kStandingWindow = 10;

// The classifier's period (from samples) and the watch's agree to this, or
// they are not the same orbit.
constexpr double kSamePeriod = 1e-4;

// A run whose windows keep failing is left to the whole transient.
constexpr int kMostWindows = 3;

// Samples of [clock] taken from the steps of a run as they pass.
class WindowSampler {
 public:
  explicit WindowSampler(const integrate::SampleClock& clock) : clock_(clock) {
    samples_.reserve(static_cast<std::size_t>(clock.count()));
  }
  // After each step: the samples it covers.
  void take(simulation::SteppedRun& run, simulation::InitialState* endState) {
    while (next_ < clock_.count() && clock_.time(next_) <= run.time()) {
      const simulation::Sample s = run.sampleAt(clock_.time(next_++), view_);
      samples_.push_back(classifierSample(s));
      if (endState) last_ = s;
    }
  }
  bool complete() const { return next_ == clock_.count(); }
  const std::vector<analysis::TrajectorySample>& samples() const { return samples_; }
  const simulation::Sample& last() const { return last_; }

 private:
  integrate::SampleClock clock_;
  std::int64_t next_ = 0;
  model::PolarView view_;  // fresh, as for a run sampled only in its window
  std::vector<analysis::TrajectorySample> samples_;
  simulation::Sample last_;
};

// Whether the window's verdict is the attractor the watch identified.
bool confirms(const Classification& c, const analysis::Identified& id) {
  if (!c.settled) return false;
  switch (id.kind) {
    case Attractor::kFixedPoint:
      return c.motion == Motion::kStraight || c.motion == Motion::kMotionless;
    case Attractor::kRotation:
      // A rotation at rate 0 (free straight motion) is one too.
      return c.motion == Motion::kCircular || c.motion == Motion::kStraight;
    case Attractor::kClosedOrbit:
      return c.periodic && c.period && std::abs(*c.period - id.period) <= kSamePeriod * id.period;
  }
  return false;
}

}  // namespace

Classification classifyEarly(const simulation::RunSpec& spec, double timeLimit,
                             simulation::InitialState* endState, EarlyStop* how) {
  if (!simulation::SteppedRun::supports(spec) || !(spec.time.transient > 0.0)) {
    return classifyRun(spec, timeLimit, endState);
  }
  EarlyStop stop;
  const double transient = spec.time.transient;
  // classifyRun's window, whose last sample is where its run's steps end.
  const integrate::SampleClock windowClock(transient, kClassifySampling, simulation::endTime(spec));
  const double end = windowClock.last();
  simulation::SteppedRun run(spec);
  analysis::AttractorWatch watch(run.model());
  const auto& stepper = run.stepper();
  const analysis::AttractorWatch::DenseState dense =
      [&](double t, simulation::SteppedRun::State& y) { run.stateAt(t, y); };
  std::optional<analysis::Identified> found;
  std::optional<WindowSampler> check;
  auto finish = [&](bool early) {
    stop.early = early;
    stop.time = run.time();
    stop.steps = run.steps();
    if (how) *how = stop;
  };
  // Every step ends where classifyRun's first run ends them (at `end`), so
  // that the window [transient, end] below is sampled from the same steps.
  while (run.time() < transient) {
    run.step(end);
    if (check) {
      check->take(run, endState);
      if (!check->complete()) continue;
      Classification c = analysis::classifyTrajectory(check->samples(), spec.parameters);
      if (confirms(c, *found)) {
        if (found->kind == Attractor::kClosedOrbit) {
          c.period = found->period;
          c.omega = model::kTwoPi / found->period;
        }
        storeEndState(check->last(), endState);
        stop.kind = found->kind;
        finish(true);
        return c;
      }
      ++stop.rejected;
      check.reset();
      found.reset();
      watch.reset();
      continue;
    }
    if (stop.rejected >= kMostWindows) continue;
    found = watch.observe(stepper.stepStart(), stepper.stepStartState(), stepper.stepStartSlope(),
                          run.time(), stepper.state(), stepper.slope(), dense);
    if (!found) continue;
    const double span =
        found->kind == Attractor::kClosedOrbit ? kWindowPeriods * found->period : kStandingWindow;
    if (run.time() + span > transient) {
      found.reset();  // the transient's own window comes first
      continue;
    }
    check.emplace(integrate::SampleClock(run.time(), kClassifySampling, run.time() + span));
  }
  run.countEvaluations(watch.evaluations());
  // Not identified in time: classifyRun's first window, from the same steps.
  WindowSampler window(windowClock);
  window.take(run, endState);
  while (!window.complete()) {
    run.step(end);
    window.take(run, endState);
  }
  Classification c = analysis::classifyTrajectory(window.samples(), spec.parameters);
  finish(false);
  if (c.settled) {
    storeEndState(window.last(), endState);
    return c;
  }
  // Then classifyRun's longer transients, each a run of its own.
  const double next = std::max(2.0 * transient, simulation::endTime(spec));
  if (next + spec.time.duration > timeLimit) {
    storeEndState(window.last(), endState);
    return c;
  }
  simulation::RunSpec longer = spec;
  longer.time.transient = next;
  c = classifyRun(longer, timeLimit, endState);
  stop.time += simulation::endTime(longer);
  if (how) how->time = stop.time;
  return c;
}

}  // namespace spp::pipeline
