#pragma once

#include "integrate/checkpoint.h"
#include "integrate/numerical_failure.h"
#include "integrate/sample_clock.h"
#include "integrate/step_statistics.h"

namespace spp::integrate {

// One classical Runge-Kutta step of size dt from y, given f0 = f(y).
// Always inlined: GCC kept it out of line in every loop that calls it (the
// run, the shooting), and the call with its states passed through memory
// made a step 1.15 times the plain C loop's arithmetic (bench: spp_bench
// --benchmark_filter=Step).
template <class Model>
[[gnu::always_inline]] inline void rk4Step(const Model& model, const typename Model::State& y,
                                           const typename Model::State& f0, double dt,
                                           typename Model::State& out) {
  using State = typename Model::State;
  State k2, k3, k4, tmp;
  tmp.noalias() = y + (0.5 * dt) * f0;
  model.derivative(tmp, k2);
  tmp.noalias() = y + (0.5 * dt) * k2;
  model.derivative(tmp, k3);
  tmp.noalias() = y + dt * k3;
  model.derivative(tmp, k4);
  out.noalias() = y + (dt / 6.0) * (f0 + 2.0 * (k2 + k3) + k4);
}

namespace detail {

// Steps k, k + 1, ... from (t0 + k dt, y) with f0 = f(y), `next` being the
// first sample still to give.
template <class Model, class Sink>
void rk4Run(const Model& model, typename Model::State y, typename Model::State f0, std::int64_t k,
            double t0, double dt, std::int64_t next, const SampleClock& clock, Sink& sink,
            StepStatistics& stats, CheckpointRecorder<typename Model::State>* recorder) {
  using State = typename Model::State;
  State y1, f1, sample;
  for (; next < clock.count(); ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const double t1 = t0 + static_cast<double>(k + 1) * dt;
    // This step gives the sample asked for: the checkpoint is where it begins.
    while (recorder && recorder->wantedBy(clock, t1)) {
      if (!recorder->take({.t = t, .y = y, .slope = f0, .step = k, .sample = next})) return;
    }
    rk4Step(model, y, f0, dt, y1);
    stats.evaluations += 3;
    ++stats.accepted;
    if (!Model::isRegular(y1)) {
      throw NumericalFailure("the state stopped being finite or ran away", t1, toVector(y1));
    }
    model.derivative(y1, f1);
    ++stats.evaluations;
    while (next < clock.count() && clock.time(next) <= t1) {
      const double ts = clock.time(next++);
      const double th = (ts - t) / dt;
      const double th2 = th * th, th3 = th2 * th;
      sample.noalias() = (2 * th3 - 3 * th2 + 1) * y + ((th3 - 2 * th2 + th) * dt) * f0 +
                         (3 * th2 - 2 * th3) * y1 + ((th3 - th2) * dt) * f1;
      sink.sample(ts, sample);
    }
    y = y1;
    f0 = f1;
    sink.stepped(t1);
  }
}

}  // namespace detail

// Fixed-step RK4 (the paper's method, dt = 1e-4) from (t0, y) until the clock's
// last sample. The steps stay on the grid t0 + k dt whatever the sampling; a
// sample between grid points comes from the cubic Hermite interpolant of the
// step (both end slopes are evaluated anyway: f(y1) is the next step's f0), so
// that samples fall at exact times without bending the trajectory to them.
// sink.sample(t, y) is called once per sample, in order, and sink.stepped(t)
// after every step (for progress reports). A recorder is handed its
// checkpoints on the way (and may stop the run).
template <class Model, class Sink>
StepStatistics integrateRk4(const Model& model, typename Model::State y, double t0, double dt,
                            const SampleClock& clock, Sink&& sink,
                            CheckpointRecorder<typename Model::State>* recorder = nullptr) {
  StepStatistics stats;
  typename Model::State f0;
  model.derivative(y, f0);
  ++stats.evaluations;
  while (recorder && recorder->wantedBy(clock, t0)) {
    if (!recorder->take({.t = t0, .y = y, .slope = f0})) return stats;
  }
  std::int64_t next = 0;
  while (next < clock.count() && clock.time(next) <= t0) sink.sample(clock.time(next++), y);
  detail::rk4Run(model, y, f0, 0, t0, dt, next, clock, sink, stats, recorder);
  return stats;
}

// The same run (the same t0, dt and clock) taken up at one of its
// checkpoints: the samples from the checkpoint's on, bit for bit those of
// the run from t0. The statistics count the steps from the checkpoint.
template <class Model, class Sink>
StepStatistics integrateRk4From(const Model& model, const Checkpoint<typename Model::State>& from,
                                double t0, double dt, const SampleClock& clock, Sink&& sink) {
  StepStatistics stats;
  std::int64_t next = from.sample;
  // Only a checkpoint at the run's start has samples at its time still to give.
  while (next < clock.count() && clock.time(next) <= from.t)
    sink.sample(clock.time(next++), from.y);
  detail::rk4Run(model, from.y, from.slope, from.step, t0, dt, next, clock, sink, stats, nullptr);
  return stats;
}

}  // namespace spp::integrate
