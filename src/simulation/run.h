#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "integrate/sample_clock.h"
#include "integrate/step_statistics.h"
#include "model/full_model.h"
#include "model/polar_view.h"
#include "simulation/run_spec.h"

// Turns a run description into a sampled trajectory, whatever its equations
// and integrator: the one place that knows how a run maps onto models.
namespace spp::simulation {

// One sample in every representation: the tensor components and the polar view.
// For the reduced equations v1 ... S12 are derived from (v, phi, s, theta).
struct Sample {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double v1 = 0.0;
  double v2 = 0.0;
  double s11 = 0.0;
  double s12 = 0.0;
  model::PolarState polar;
};

// The sample of a state of the full model at time t; `view` keeps the angles
// where v or s is 0, as along a run.
Sample fullModelSample(double t, const model::FullModel::State& y, model::PolarView& view);

struct RunResult {
  integrate::StepStatistics steps;
  std::int64_t samples = 0;
};

// The state blew up or the equations became singular (exit code 3). The
// message names the time and the state.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // What a script reads without taking the message apart (the Python
  // module's NumericalFailure): the time, and the state by variable name.
  using State = std::vector<std::pair<std::string, double>>;
  SimulationFailure(const std::string& message, double time, State state)
      : std::runtime_error(message), time_(time), state_(std::move(state)) {}
  double time() const { return time_; }  // NaN where not known
  const State& state() const { return state_; }

 private:
  double time_ = std::numeric_limits<double>::quiet_NaN();
  State state_;
};

struct RunCallbacks {
  std::function<void(const Sample&)> onSample;
  // Called every few thousand steps with the simulated time reached.
  std::function<void(double t)> onProgress;
};

// Where a run can be taken up again so that it gives the samples of the run
// from t = 0 bit for bit (integrate::Checkpoint, whatever the equations):
// the integrator's state at the start of an accepted step, and what the
// samples' polar view had seen by then.
struct Checkpoint {
  double t = 0;
  std::vector<double> y;      // the equations' state, in their variables' order
  std::vector<double> slope;  // its time derivative
  double h = 0;               // dopri5: the step size tried next
  std::int64_t step = 0;      // rk4: the steps taken from t = 0
  std::int64_t sample = 0;    // the first sample still to come, of the run's clock
  // The full equations: the last (v1, v2) and (S11, S12) before that sample
  // that were not 0 (0 where there was none). Where v or s is 0 the samples
  // keep the angle last seen, so a run taken up must have seen the same.
  std::array<double, 2> lastV{0.0, 0.0};
  std::array<double, 2> lastS{0.0, 0.0};
  // dopri5: the collapse rule's count (integrate::Checkpoint).
  double windowStart = 0;
  std::int64_t windowSteps = 0;
};

// Checkpoints a run records on the way.
struct CheckpointRequest {
  // Sample indices of the run's clock, ascending: for each, the last
  // checkpoint from which that sample is still to come. Indices past the
  // clock's end are never reached.
  std::vector<std::int64_t> beforeSamples;
  // Called with each, in order, before the run gives that sample; returns
  // whether the run goes on (false: run() returns there).
  std::function<bool(std::size_t index, const Checkpoint&)> onCheckpoint;
};

// Integrates from t = 0 and samples every `every` time units on
// [transient, transient + duration] (both ends included). Throws SimulationFailure.
RunResult run(const RunSpec& spec, double every, const RunCallbacks& callbacks);

// The same with any sample times (they may start inside the transient).
RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks);

// The same, recording checkpoints on the way.
RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks, const CheckpointRequest& record);

// The same run taken up at a checkpoint that a run of this spec with this
// clock recorded: the samples from checkpoint.sample on, the same bytes.
// RunResult counts the steps and samples from there. Throws
// std::invalid_argument for a checkpoint of other equations.
RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks, const Checkpoint& from);

}  // namespace spp::simulation
