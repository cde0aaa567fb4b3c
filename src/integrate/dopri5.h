#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "integrate/checkpoint.h"
#include "integrate/numerical_failure.h"
#include "integrate/sample_clock.h"
#include "integrate/step_statistics.h"

namespace spp::integrate {

struct Dopri5Settings {
  double rtol = 1e-9;
  double atol = 1e-12;
  double firstStep = 1e-4;
  double maxStep = std::numeric_limits<double>::infinity();
};

// A run stuck at steps that no longer shrink to the collapse floor: where the
// reduced equations' s = 0 line traps a state (the electric force at h = h*,
// the Fig 6 line's gamma = 0.6 column), steps of 3e-7 were accepted and
// rejected by the million, 1.3 s a run, before the step finally collapsed.
// Each block of kCollapseSteps accepted steps that advances less than
// kCollapseSteps x kCollapsedMeanStep time units is a collapse too (a trap is
// caught within two blocks). A smooth attractor needs nothing like them:
// dopri5's steps shrink only as rtol^(1/5), ten times from rtol 1e-9 to the
// tightest a scene allows (1e-14). The count goes into checkpoints, so a run
// taken up fails where the whole run fails. Absolute, not relative to t like
// the floor (which is where t + h no longer differs from t): a long run's
// ordinary steps would fall under a fraction of its time.
inline constexpr std::int64_t kCollapseSteps = 100000;
inline constexpr double kCollapsedMeanStep = 1e-6;

// Adaptive Dormand-Prince 5(4) with Hairer's fourth-order dense output (the
// coefficients of his DOPRI5 code), one accepted step at a time, so that a
// caller can look at every step (and stop when it has seen enough) while the
// step sizes stay free of what it samples.
//
// Hand-written rather than Boost.Odeint's runge_kutta_dopri5 dense-output
// stepper: that one needs a state algebra for Eigen fixed-size vectors, takes
// its own error norm (max instead of RMS) and cannot flag a runaway state on
// each accepted step, which spp needs for exit code 3; the whole method is the
// eighty lines below.
template <class Model>
class Dopri5Stepper {
 public:
  using State = typename Model::State;

  Dopri5Stepper(const Model& model, const State& y0, double t0, const Dopri5Settings& settings)
      : model_(model), settings_(settings), t_(t0), windowStart_(t0), y_(y0) {
    model_.derivative(y_, k1_);
    ++stats_.evaluations;
    h_ = std::min(settings_.firstStep, settings_.maxStep);
  }

  // Taken up at a checkpoint of a run with the same model and settings: the
  // steps from there are that run's steps, bit for bit.
  Dopri5Stepper(const Model& model, const Checkpoint<State>& from, const Dopri5Settings& settings)
      : model_(model),
        settings_(settings),
        t_(from.t),
        h_(from.h),
        windowStart_(from.windowStart),
        windowSteps_(from.windowSteps),
        y_(from.y),
        k1_(from.slope) {}

  // One accepted step, shortened so as not to pass tEnd (it lands on tEnd
  // exactly). Throws NumericalFailure.
  void step(double tEnd) {
    // Fifth- minus fourth-order weights: the local error estimate.
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    hTried_ = h_;
    windowStartTried_ = windowStart_;
    windowStepsTried_ = windowSteps_;
    while (true) {
      const bool finalStep = t_ + h_ >= tEnd;
      if (finalStep) h_ = tEnd - t_;
      stages();
      err_.noalias() = h_ * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
      double sum = 0.0;
      for (int i = 0; i < y_.size(); ++i) {
        const double size =
            Model::isUnbounded(i) ? 1.0 : std::max(std::abs(y_[i]), std::abs(y1_[i]));
        const double ratio = err_[i] / (settings_.atol + settings_.rtol * size);
        sum += ratio * ratio;
      }
      const double norm = std::sqrt(sum / static_cast<double>(y_.size()));

      if (!(norm <= 1.0)) {
        // Rejected (or NaN): shrink and retry, never growing right after a rejection.
        ++stats_.rejected;
        lastRejected_ = true;
        h_ *= std::isfinite(norm) ? std::max(0.2, 0.9 * std::pow(norm, -0.2)) : 0.1;
        if (!(h_ > 1e-14 * std::max(1.0, std::abs(t_)))) {
          throw NumericalFailure(
              "the adaptive step size collapsed (the equations are singular here)", t_,
              toVector(y_));
        }
        continue;
      }
      ++stats_.accepted;
      if (!Model::isRegular(y1_)) {
        throw NumericalFailure("the state stopped being finite or ran away", t_ + h_,
                               toVector(y1_));
      }
      const double grow = norm > 0.0 ? 0.9 * std::pow(norm, -0.2) : 5.0;
      const double factor = lastRejected_ ? std::min(1.0, grow) : std::clamp(grow, 0.2, 5.0);
      lastRejected_ = false;
      // The step just taken, kept for its dense output.
      t0_ = t_;
      h0_ = h_;
      y0_ = y_;
      f0_ = k1_;
      denseReady_ = false;
      t_ = finalStep ? tEnd : t_ + h_;
      y_ = y1_;
      k1_ = k7_;  // first same as last
      h_ = std::min(h_ * factor, settings_.maxStep);
      if (++windowSteps_ == kCollapseSteps) {
        const double least = kCollapsedMeanStep * static_cast<double>(kCollapseSteps);
        // A step cap under the mean (maxStep) would trip it on any run.
        if (settings_.maxStep > kCollapsedMeanStep && t_ - windowStart_ < least) {
          throw NumericalFailure(
              "the adaptive step size collapsed (the equations are singular here)", t_,
              toVector(y_));
        }
        windowSteps_ = 0;
        windowStart_ = t_;
      }
      return;
    }
  }

  // The time and state reached, and f of that state.
  double time() const { return t_; }
  const State& state() const { return y_; }
  const State& slope() const { return k1_; }
  // The last step: from stepStart() to time(), from stepStartState().
  double stepStart() const { return t0_; }
  const State& stepStartState() const { return y0_; }
  const State& stepStartSlope() const { return f0_; }

  // Checkpoints (the run's first sample still to come is `sample`): where
  // the stepper is now, and where the last step started. Every accepted step
  // leaves the stepper with nothing else: no rejection is carried over.
  Checkpoint<State> checkpoint(std::int64_t sample) const {
    return {.t = t_,
            .y = y_,
            .slope = k1_,
            .h = h_,
            .sample = sample,
            .windowStart = windowStart_,
            .windowSteps = windowSteps_};
  }
  Checkpoint<State> lastStepCheckpoint(std::int64_t sample) const {
    return {.t = t0_,
            .y = y0_,
            .slope = f0_,
            .h = hTried_,
            .sample = sample,
            .windowStart = windowStartTried_,
            .windowSteps = windowStepsTried_};
  }

  // The state at ts within the last step, from the dense output.
  void stateAt(double ts, State& out) {
    if (!denseReady_) prepareDense();
    const double th = (ts - t0_) / h0_, th1 = 1.0 - th;
    out.noalias() = y0_ + th * (r2_ + th1 * (r3_ + th * (r4_ + th1 * r5_)));
  }

  const StepStatistics& statistics() const { return stats_; }
  // Evaluations made outside the steps (events located by a caller).
  void countEvaluations(std::int64_t n) { stats_.evaluations += n; }

 private:
  void stages() {
    // Butcher tableau (autonomous equations: the stage times are unused).
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                     a76 = 11.0 / 84;
    const double h = h_;
    tmp_.noalias() = y_ + h * (a21 * k1_);
    model_.derivative(tmp_, k2_);
    tmp_.noalias() = y_ + h * (a31 * k1_ + a32 * k2_);
    model_.derivative(tmp_, k3_);
    tmp_.noalias() = y_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    model_.derivative(tmp_, k4_);
    tmp_.noalias() = y_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    model_.derivative(tmp_, k5_);
    tmp_.noalias() = y_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    model_.derivative(tmp_, k6_);
    y1_.noalias() = y_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    model_.derivative(y1_, k7_);
    stats_.evaluations += 6;
  }

  void prepareDense() {
    constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                     d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                     d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
    const double h = h0_;
    r2_ = y_ - y0_;
    r3_ = h * f0_ - r2_;
    r4_ = r2_ - h * k1_ - r3_;  // k1_ is the step's k7 now
    r5_ = h * (d1 * f0_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k1_);
    denseReady_ = true;
  }

  const Model& model_;
  Dopri5Settings settings_;
  StepStatistics stats_;
  double t_, h_ = 0, t0_ = 0, h0_ = 1;
  // The accepted steps since windowStart_ (kCollapseSteps).
  double windowStart_;
  std::int64_t windowSteps_ = 0;
  double hTried_ = 0;  // h_ as the last step() began, and the window's count
  double windowStartTried_ = 0;
  std::int64_t windowStepsTried_ = 0;
  bool lastRejected_ = false, denseReady_ = false;
  State y_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, tmp_, y1_, err_;
  State y0_, f0_, r2_, r3_, r4_, r5_;
};

namespace detail {

// The run from the stepper's state on, `next` being the first sample still
// to give: the samples at or before its time (at a run's start), then step
// by step to the clock's last sample.
template <class Model, class Sink>
StepStatistics dopri5Run(Dopri5Stepper<Model>& stepper, std::int64_t next, const SampleClock& clock,
                         Sink& sink, CheckpointRecorder<typename Model::State>* recorder) {
  const std::int64_t first = next;
  while (recorder && recorder->wantedBy(clock, stepper.time())) {
    if (!recorder->take(stepper.checkpoint(first))) return stepper.statistics();
  }
  while (next < clock.count() && clock.time(next) <= stepper.time())
    sink.sample(clock.time(next++), stepper.state());

  const double tEnd = clock.last();
  typename Model::State sample;
  while (next < clock.count()) {
    const std::int64_t before = next;
    stepper.step(tEnd);
    // The step just taken gives the sample asked for: the checkpoint is where it began.
    while (recorder && recorder->wantedBy(clock, stepper.time())) {
      if (!recorder->take(stepper.lastStepCheckpoint(before))) return stepper.statistics();
    }
    while (next < clock.count() && clock.time(next) <= stepper.time()) {
      const double ts = clock.time(next++);
      stepper.stateAt(ts, sample);
      sink.sample(ts, sample);
    }
    sink.stepped(stepper.time());
  }
  return stepper.statistics();
}

}  // namespace detail

// Integrates from (t0, y) to the clock's last sample; samples fall at exact
// times from the dense output, so the same scene gives the same trajectory
// whatever the sampling interval. The sink is called as in integrateRk4.
// A recorder is handed its checkpoints on the way (and may stop the run).
template <class Model, class Sink>
StepStatistics integrateDopri5(const Model& model, typename Model::State y, double t0,
                               const Dopri5Settings& settings, const SampleClock& clock,
                               Sink&& sink,
                               CheckpointRecorder<typename Model::State>* recorder = nullptr) {
  if (recorder) {
    Dopri5Stepper<Model> stepper(model, y, t0, settings);
    return detail::dopri5Run(stepper, 0, clock, sink, recorder);
  }
  std::int64_t next = 0;
  while (next < clock.count() && clock.time(next) <= t0) sink.sample(clock.time(next++), y);
  if (next == clock.count()) return {};
  Dopri5Stepper<Model> stepper(model, y, t0, settings);
  return detail::dopri5Run(stepper, next, clock, sink, nullptr);
}

// The same run taken up at one of its checkpoints, with the same settings
// and clock: the samples from the checkpoint's on, bit for bit those of the
// run from t0. The statistics count the steps from the checkpoint.
template <class Model, class Sink>
StepStatistics integrateDopri5From(const Model& model,
                                   const Checkpoint<typename Model::State>& from,
                                   const Dopri5Settings& settings, const SampleClock& clock,
                                   Sink&& sink) {
  Dopri5Stepper<Model> stepper(model, from, settings);
  return detail::dopri5Run(stepper, from.sample, clock, sink, nullptr);
}

}  // namespace spp::integrate
