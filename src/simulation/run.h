#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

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
};

struct RunCallbacks {
  std::function<void(const Sample&)> onSample;
  // Called every few thousand steps with the simulated time reached.
  std::function<void(double t)> onProgress;
};

// Integrates from t = 0 and samples every `every` time units on
// [transient, transient + duration] (both ends included). Throws SimulationFailure.
RunResult run(const RunSpec& spec, double every, const RunCallbacks& callbacks);

// The same with any sample times (they may start inside the transient).
RunResult run(const RunSpec& spec, const integrate::SampleClock& clock,
              const RunCallbacks& callbacks);

}  // namespace spp::simulation
