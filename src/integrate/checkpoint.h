#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "integrate/sample_clock.h"

namespace spp::integrate {

// Where a run can be taken up again so that it goes on bit for bit as the
// uninterrupted run: the integrator's whole state at the start of an accepted
// step (or at the run's start). The run taken up keeps the same clock (sample
// k at first + k * every, not counted again from the checkpoint), the same
// settings, and for RK4 the same start time and step.
template <class State>
struct Checkpoint {
  double t = 0;             // where the step starts
  State y;                  // the state at t
  State slope;              // f(y): the first stage of the step (Dormand-Prince reuses its last)
  double h = 0;             // Dormand-Prince: the step size it tries first from t
  std::int64_t step = 0;    // RK4: the steps taken, t = t0 + step * dt
  std::int64_t sample = 0;  // the first sample of the clock the run taken up gives
  // Dormand-Prince: the collapse rule's count (kCollapseSteps), so that a run
  // taken up fails where the whole run fails.
  double windowStart = 0;
  std::int64_t windowSteps = 0;
};

// Asks a run for checkpoints: for each sample index in `before` (ascending),
// the last checkpoint from which that sample is still to come (the start of
// the step that gives it). `taken(i, checkpoint)` is called with each, in
// order, before the run gives sample `before[i]`, and returns whether the
// run goes on (false: the integration returns there).
template <class State>
class CheckpointRecorder {
 public:
  using Taken = std::function<bool(std::size_t, const Checkpoint<State>&)>;

  CheckpointRecorder(std::vector<std::int64_t> before, Taken taken)
      : before_(std::move(before)), taken_(std::move(taken)) {}

  // The next sample asked for; max() once every checkpoint is taken.
  std::int64_t wanted() const {
    return next_ < before_.size() ? before_[next_] : std::numeric_limits<std::int64_t>::max();
  }
  // Whether the step from t to `reached` gives the next sample asked for.
  bool wantedBy(const SampleClock& clock, double reached) const {
    const std::int64_t w = wanted();
    return w < clock.count() && clock.time(w) <= reached;
  }
  // Hands the checkpoint for the next sample asked for on; false: stop the run.
  bool take(const Checkpoint<State>& c) { return taken_(next_++, c); }

 private:
  std::vector<std::int64_t> before_;
  Taken taken_;
  std::size_t next_ = 0;
};

}  // namespace spp::integrate
