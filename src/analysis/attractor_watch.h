#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>

#include "model/full_model.h"

// Watches a run of the full model step by step and says when it has reached
// its attractor, so that a classification need not integrate a fixed
// transient: it tells when, not what (naming stays the classifier's, on a
// short window sampled after this says so).
//
// Said only where the state has converged far beyond what the classifier
// resolves, since a run stopped here must get the class a run over the whole
// transient gets; near a bifurcation line, where the approach is slow, it
// says nothing and the run takes its whole transient:
//  - a stable fixed point: the state within 1e-7 of its size of a fixed
//    point (found by Newton's method) where every eigenvalue of the Jacobian
//    is below -1e-4 (a saddle lingered near, or a decay too slow to trust,
//    is not one);
//  - with no force on (rotation symmetry), a stable uniform rotation: the
//    rotation invariants |v|^2, |S|^2, v.S.v stationary to 1e-7, and the
//    Jacobian in the co-rotating frame stable but for its one zero eigenvalue;
//  - a closed orbit: the states at the maxima of |v| (a section every orbit
//    but a uniform rotation crosses) repeat after k returns, k <= 8, over
//    three periods: each miss below 1e-7 of the orbit's size, or below 1e-6
//    and shrinking by at least a factor 0.8 a period (a geometric approach,
//    whose remaining way is a few misses).
namespace spp::analysis {

enum class Attractor { kFixedPoint, kRotation, kClosedOrbit };

struct Identified {
  Attractor kind = Attractor::kFixedPoint;
  double time = 0;    // when it was identified
  double period = 0;  // closed orbit: the time of k returns, from the section's crossings
  int returns = 0;    // closed orbit: k
};

class AttractorWatch {
 public:
  using State = model::FullModel::State;
  // The state at a time inside the last step (the integrator's dense output).
  using DenseState = std::function<void(double t, State& out)>;

  explicit AttractorWatch(const model::FullModel& model);

  // After each accepted step from (t0, y0) with slope f0 to (t1, y1) with slope f1.
  std::optional<Identified> observe(double t0, const State& y0, const State& f0, double t1,
                                    const State& y1, const State& f1, const DenseState& stateAt);
  // Forgets what it has seen (after a verdict it did not lead to).
  void reset();
  // Right-hand-side evaluations made to place section crossings.
  std::int64_t evaluations() const { return evaluations_; }

 private:
  struct Return {
    double t;
    model::FullModel::Core core;
    Eigen::Vector4d lo, hi;  // the orbit's range since the previous return
  };
  bool nearStableFixedPoint(const model::FullModel::Core& c, double scale);
  bool stableRotation(const State& y, const State& f) const;
  double locateMaximum(double t0, double t1, const DenseState& stateAt, State& at);
  std::optional<Identified> closedOrbit(double t);

  const model::FullModel& model_;
  bool symmetric_;  // no force: rotations map solutions onto solutions
  std::deque<Return> returns_;
  Eigen::Vector4d lo_, hi_;  // the range since the last return
  // The fixed point last looked for from near `tried_`, and its stability.
  std::optional<model::FullModel::Core> tried_, point_;
  bool stable_ = false;
  bool rotationTried_ = false;
  std::int64_t evaluations_ = 0;
};

}  // namespace spp::analysis
