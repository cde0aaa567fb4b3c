#include "simulation/stepped_run.h"

#include "simulation/failure_message.h"
#include "util/stop.h"

namespace spp::simulation {

bool SteppedRun::supports(const RunSpec& spec) {
  return spec.equations == Equations::kFull && spec.integrator.method == Method::kDopri5;
}

SteppedRun::State SteppedRun::initialState(const RunSpec& spec) {
  State y0;
  y0 << spec.initial.position[0], spec.initial.position[1], spec.initial.v[0], spec.initial.v[1],
      spec.initial.S[0], spec.initial.S[1];
  return y0;
}

SteppedRun::SteppedRun(const RunSpec& spec)
    : model_(spec.parameters),
      stepper_(model_, initialState(spec), 0.0,
               integrate::Dopri5Settings{.rtol = spec.integrator.rtol,
                                         .atol = spec.integrator.atol,
                                         .firstStep = spec.integrator.dt}) {}

void SteppedRun::step(double tEnd) {
  try {
    stepper_.step(tEnd);
  } catch (const integrate::NumericalFailure& f) {
    throw simulationFailure<model::FullModel>(f);
  }
  // As often as run() looks: a stop request is seen within a millisecond.
  if ((++steps_ & 0x3fff) == 0) util::throwIfStopped();
}

Sample SteppedRun::sampleAt(double t, model::PolarView& view) {
  State y;
  stepper_.stateAt(t, y);
  return fullModelSample(t, y, view);
}

}  // namespace spp::simulation
