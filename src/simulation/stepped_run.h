#pragma once

#include <cstdint>

#include "integrate/dopri5.h"
#include "model/full_model.h"
#include "model/polar_view.h"
#include "simulation/run.h"
#include "simulation/run_spec.h"

namespace spp::simulation {

// A run of the full model with Dormand-Prince that its caller steps: to look
// at every step (and stop when it has seen enough) and to sample only where
// it wants. Steps end where run() would end them for the same end time, and
// samples come from the same dense output, so a window sampled here has the
// bytes run() gives it.
class SteppedRun {
 public:
  using State = model::FullModel::State;

  // The runs it takes: the full equations with the adaptive method.
  static bool supports(const RunSpec& spec);

  explicit SteppedRun(const RunSpec& spec);
  SteppedRun(const SteppedRun&) = delete;
  SteppedRun& operator=(const SteppedRun&) = delete;

  // One accepted step, not beyond tEnd. Throws SimulationFailure; checks for
  // a stop request every few thousand steps.
  void step(double tEnd);
  double time() const { return stepper_.time(); }
  std::int64_t steps() const { return steps_; }
  const integrate::Dopri5Stepper<model::FullModel>& stepper() const { return stepper_; }
  // The state inside the last step.
  void stateAt(double t, State& out) { stepper_.stateAt(t, out); }
  Sample sampleAt(double t, model::PolarView& view);
  const model::FullModel& model() const { return model_; }
  std::int64_t evaluations() const { return stepper_.statistics().evaluations; }
  void countEvaluations(std::int64_t n) { stepper_.countEvaluations(n); }

 private:
  static State initialState(const RunSpec& spec);

  model::FullModel model_;
  integrate::Dopri5Stepper<model::FullModel> stepper_;
  std::int64_t steps_ = 0;
};

}  // namespace spp::simulation
