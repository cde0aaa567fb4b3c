#include "simulation/run.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "integrate/dopri5.h"
#include "integrate/numerical_failure.h"
#include "integrate/rk4.h"
#include "model/angles.h"
#include "model/full_model.h"
#include "model/reduced_model.h"
#include "simulation/failure_message.h"
#include "util/stop.h"

namespace spp::simulation {
namespace {

using model::FullModel;
using model::ReducedModel;
using model::ReducedSModel;

}  // namespace

Sample fullModelSample(double t, const FullModel::State& y, model::PolarView& view) {
  Sample s;
  s.t = t;
  s.x = y[FullModel::kX];
  s.y = y[FullModel::kY];
  s.v1 = y[FullModel::kV1];
  s.v2 = y[FullModel::kV2];
  s.s11 = y[FullModel::kS11];
  s.s12 = y[FullModel::kS12];
  s.polar = view(s.v1, s.v2, s.s11, s.s12);
  return s;
}

namespace {

// Sample from a state of each model.
Sample observe(const FullModel&, double t, const FullModel::State& y, model::PolarView& view) {
  return fullModelSample(t, y, view);
}

Sample fromReduced(double t, double x, double y, double phi, double psi, double v, double s) {
  // (s, psi) and (-s, psi + pi/2) are the same tensor; outputs have s >= 0.
  if (s < 0.0) {
    s = -s;
    psi += 0.5 * model::kPi;
  }
  Sample out;
  out.t = t;
  out.x = x;
  out.y = y;
  out.polar.v = v;
  out.polar.s = s;
  out.polar.phi = model::wrap(phi, model::kTwoPi);
  out.polar.theta = model::wrap(phi + psi, model::kPi);
  out.polar.psi = model::wrap(psi, model::kPi);
  const model::TensorComponents c = model::toTensor(v, phi, s, phi + psi);
  out.v1 = c.v1;
  out.v2 = c.v2;
  out.s11 = c.s11;
  out.s12 = c.s12;
  return out;
}

Sample observe(const ReducedModel& m, double t, const ReducedModel::State& y, model::PolarView&) {
  const double phi = y[ReducedModel::kPhi], psi = y[ReducedModel::kPsi];
  const model::SlavedMagnitudes mag = m.magnitudes(phi, psi);
  return fromReduced(t, y[ReducedModel::kX], y[ReducedModel::kY], phi, psi, mag.v, mag.s);
}

Sample observe(const ReducedSModel& m, double t, const ReducedSModel::State& y, model::PolarView&) {
  const double phi = y[ReducedSModel::kPhi], psi = y[ReducedSModel::kPsi], s = y[ReducedSModel::kS];
  return fromReduced(t, y[ReducedSModel::kX], y[ReducedSModel::kY], phi, psi, m.speed(phi, psi, s),
                     s);
}

template <class Model>
struct Sink {
  const Model& model;
  const RunCallbacks& callbacks;
  model::PolarView view;
  std::int64_t samples = 0;
  std::int64_t steps = 0;
  // While recording checkpoints: what the view has seen (Checkpoint::lastV, lastS).
  bool tracking = false;
  std::array<double, 2> lastV{0.0, 0.0};
  std::array<double, 2> lastS{0.0, 0.0};

  void sample(double t, const typename Model::State& y) {
    ++samples;
    if constexpr (std::is_same_v<Model, FullModel>) {
      // PolarView's own tests: it keeps an angle where these are 0.
      if (tracking) {
        if (std::hypot(y[FullModel::kV1], y[FullModel::kV2]) > 0.0)
          lastV = {y[FullModel::kV1], y[FullModel::kV2]};
        if (2.0 * std::hypot(y[FullModel::kS11], y[FullModel::kS12]) > 0.0)
          lastS = {y[FullModel::kS11], y[FullModel::kS12]};
      }
    }
    if (callbacks.onSample) callbacks.onSample(observe(model, t, y, view));
  }
  void stepped(double t) {
    // Every 16384 steps (well under a millisecond): a stop request and progress.
    if ((++steps & 0x3fff) == 0) {
      util::throwIfStopped();
      if (callbacks.onProgress) callbacks.onProgress(t);
    }
  }
};

template <class State>
State stateOf(const std::vector<double>& v) {
  State y;
  if (static_cast<std::size_t>(y.size()) != v.size()) {
    throw std::invalid_argument("a checkpoint of " + std::to_string(v.size()) +
                                " variables for equations of " + std::to_string(y.size()));
  }
  for (std::size_t i = 0; i < v.size(); ++i) y[static_cast<Eigen::Index>(i)] = v[i];
  return y;
}

template <class Model>
RunResult integrate(const Model& model, const typename Model::State& y0,
                    const IntegratorSettings& in, const integrate::SampleClock& clock,
                    const RunCallbacks& callbacks, const CheckpointRequest* record,
                    const Checkpoint* from) {
  using State = typename Model::State;
  Sink<Model> sink{.model = model, .callbacks = callbacks, .view = {}};
  std::optional<integrate::CheckpointRecorder<State>> recorder;
  if (record) {
    sink.tracking = true;
    recorder.emplace(record->beforeSamples,
                     [&](std::size_t i, const integrate::Checkpoint<State>& c) {
                       Checkpoint out{.t = c.t,
                                      .y = integrate::toVector(c.y),
                                      .slope = integrate::toVector(c.slope),
                                      .h = c.h,
                                      .step = c.step,
                                      .sample = c.sample,
                                      .lastV = sink.lastV,
                                      .lastS = sink.lastS,
                                      .windowStart = c.windowStart,
                                      .windowSteps = c.windowSteps};
                       return !record->onCheckpoint || record->onCheckpoint(i, out);
                     });
  }
  std::optional<integrate::Checkpoint<State>> start;
  if (from) {
    start.emplace();
    start->t = from->t;
    start->y = stateOf<State>(from->y);
    start->slope = stateOf<State>(from->slope);
    start->h = from->h;
    start->step = from->step;
    start->sample = from->sample;
    start->windowStart = from->windowStart;
    start->windowSteps = from->windowSteps;
    // The view as it was after the samples before the checkpoint's first.
    sink.view(from->lastV[0], from->lastV[1], from->lastS[0], from->lastS[1]);
  }
  integrate::CheckpointRecorder<State>* rec = recorder ? &*recorder : nullptr;
  RunResult result;
  try {
    if (in.method == Method::kRk4) {
      result.steps = start ? integrate::integrateRk4From(model, *start, 0.0, in.dt, clock, sink)
                           : integrate::integrateRk4(model, y0, 0.0, in.dt, clock, sink, rec);
    } else {
      const integrate::Dopri5Settings settings{
          .rtol = in.rtol, .atol = in.atol, .firstStep = in.dt};
      result.steps = start ? integrate::integrateDopri5From(model, *start, settings, clock, sink)
                           : integrate::integrateDopri5(model, y0, 0.0, settings, clock, sink, rec);
    }
  } catch (const integrate::NumericalFailure& f) {
    std::string hint = in.method == Method::kRk4
                           ? "; a smaller integrator.dt or method = \"dopri5\" may help"
                           : "";
    throw simulationFailure<Model>(f, hint);
  }
  result.samples = sink.samples;
  return result;
}

// The equations' model and initial state, handed to `go`.
template <class Go>
RunResult withModel(const RunSpec& spec, Go&& go) {
  const InitialState& init = spec.initial;
  switch (spec.equations) {
    case Equations::kFull: {
      FullModel::State y0;
      y0 << init.position[0], init.position[1], init.v[0], init.v[1], init.S[0], init.S[1];
      return go(FullModel(spec.parameters), y0);
    }
    case Equations::kReduced: {
      ReducedModel::State y0(init.position[0], init.position[1], init.phi, init.psi);
      return go(ReducedModel(spec.parameters), y0);
    }
    case Equations::kReducedS: {
      ReducedSModel::State y0;
      y0 << init.position[0], init.position[1], init.phi, init.psi, init.s;
      return go(ReducedSModel(spec.parameters), y0);
    }
  }
  throw std::logic_error("unknown equations");
}

RunResult runWith(const RunSpec& spec, const integrate::SampleClock& clock,
                  const RunCallbacks& callbacks, const CheckpointRequest* record,
                  const Checkpoint* from) {
  return withModel(spec, [&](const auto& model, const auto& y0) {
    return integrate(model, y0, spec.integrator, clock, callbacks, record, from);
  });
}

}  // namespace

RunResult run(const RunSpec& spec, double every, const RunCallbacks& callbacks) {
  return run(spec, integrate::SampleClock(spec.time.transient, every, endTime(spec)), callbacks);
}

RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks) {
  return runWith(spec, clock, callbacks, nullptr, nullptr);
}

RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks, const CheckpointRequest& record) {
  return runWith(spec, clock, callbacks, &record, nullptr);
}

RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks, const Checkpoint& from) {
  return runWith(spec, clock, callbacks, nullptr, &from);
}

}  // namespace spp::simulation
