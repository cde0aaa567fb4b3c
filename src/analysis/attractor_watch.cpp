#include "analysis/attractor_watch.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "analysis/stability.h"
#include "model/forces.h"

namespace spp::analysis {
namespace {

using model::FullModel;
using Core = FullModel::Core;

// Near a fixed point, Dormand-Prince at its stability limit keeps the state
// only to about rtol (1e-9) of its size: a fixed point is looked for once
// |d(v, S)/dt| is below kNearRate of the state's size, and the state counts
// as on it within kOnPoint of the point's size (a decade below the classifier's
// floor, 1e-6), in v and in S each. Rotations: the invariants' rates below
// kNearRate.
constexpr double kNearRate = 1e-7;
constexpr double kOnPoint = 1e-7;

// The slowest decay trusted: a fixed point (or, in the co-rotating frame, a
// rotation) with an eigenvalue above -1e-4 is on its way for 1e4 time units
// or more, as long as a sweep's transient: the whole transient decides.
constexpr double kSlowestRate = 1e-4;

// Misses of the closed orbit's returns, as fractions of the orbit's size: far
// below the classifier's 1e-3 of it, so that the classifier later sees a
// repeating orbit whatever the window. kSettledMiss for an orbit already at
// the integrator's noise; kShrinkingMiss where the misses still fall
// geometrically (by kContraction a period at least), so that what is left of
// the approach is a few misses more, not an unknown drift.
constexpr double kSettledMiss = 1e-7;
constexpr double kShrinkingMiss = 1e-6;
constexpr double kContraction = 0.8;

// Up to 8 returns a period (zigzag-2 crosses the section more than once a
// period), compared over three periods and sized over four.
constexpr int kMaxReturns = 8;
constexpr int kPeriods = 3;

Core coreOf(const FullModel::State& y) { return y.segment<4>(FullModel::kV1); }

// d|v|^2/dt / 2: positive while the speed grows.
double speedRise(const FullModel::State& y, const FullModel::State& f) {
  return y[FullModel::kV1] * f[FullModel::kV1] + y[FullModel::kV2] * f[FullModel::kV2];
}

}  // namespace

AttractorWatch::AttractorWatch(const FullModel& model) : model_(model) {
  const model::ForceTerms forces = model::forceTerms(model.parameters());
  symmetric_ = !forces.onVelocity && !forces.onDeformation;
  reset();
}

void AttractorWatch::reset() {
  returns_.clear();
  lo_.setConstant(INFINITY);
  hi_.setConstant(-INFINITY);
  tried_.reset();
  rotationTried_ = false;
}

bool AttractorWatch::nearStableFixedPoint(const Core& c, double scale) {
  // Newton's method and the eigenvalues once for each fixed point come near.
  if (!tried_ || (c - *tried_).lpNorm<Eigen::Infinity>() > 1e-3 * scale) {
    tried_ = c;
    point_ = solveFixedPoint(model_, c);
    stable_ = point_ && leadingGrowthRate(model_, *point_) < -kSlowestRate;
  }
  if (!stable_) return false;
  // v and S each to their own size, as the classifier holds v, s and the
  // angles (to the floor where v or s is near 0).
  const Core d = (c - *point_).cwiseAbs();
  const double v = std::max(point_->head<2>().norm(), 1e-3 * scale);
  const double s = std::max(point_->tail<2>().norm(), 1e-3 * scale);
  return std::max(d[0], d[1]) < kOnPoint * v && std::max(d[2], d[3]) < kOnPoint * s;
}

bool AttractorWatch::stableRotation(const State& y, const State& f) const {
  const Core c = coreOf(y);
  const double v2 = c[0] * c[0] + c[1] * c[1];
  const double omega = (c[0] * f[FullModel::kV2] - c[1] * f[FullModel::kV1]) / v2;
  // A rotation turns v by the angle and S by twice it: the generator G, and
  // G c the direction along the orbit, which J - omega G leaves at rest.
  FullModel::Jacobian g = FullModel::Jacobian::Zero();
  g(0, 1) = -1;
  g(1, 0) = 1;
  g(2, 3) = -2;
  g(3, 2) = 2;
  const FullModel::Jacobian corotating = model_.jacobian(c) - omega * g;
  Eigen::Vector4d re =
      Eigen::EigenSolver<FullModel::Jacobian>(corotating, false).eigenvalues().real();
  std::sort(re.data(), re.data() + 4, std::greater<>());
  return std::abs(re[0]) < kSlowestRate && re[1] < -kSlowestRate;
}

double AttractorWatch::locateMaximum(double t0, double t1, const DenseState& stateAt, State& at) {
  // Illinois regula falsi on the speed's rise, positive at t0, not at t1.
  State f;
  auto rise = [&](double t) {
    stateAt(t, at);
    model_.derivative(at, f);
    ++evaluations_;
    return speedRise(at, f);
  };
  double a = t0, b = t1, fa = rise(a), fb = rise(b);
  int side = 0;
  double t = b;
  for (int i = 0; i < 40 && b - a > 1e-13 * std::max(1.0, std::abs(b)); ++i) {
    t = (a * fb - b * fa) / (fb - fa);
    const double ft = rise(t);
    if (ft > 0) {
      a = t;
      fa = ft;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = t;
      fb = ft;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  stateAt(t, at);
  return t;
}

std::optional<Identified> AttractorWatch::closedOrbit(double t) {
  const int n = static_cast<int>(returns_.size());
  for (int k = 1; k <= kMaxReturns && n >= (kPeriods + 1) * k + 1; ++k) {
    // The orbit's size over the last four periods, and the scale of the state.
    Eigen::Vector4d lo = returns_[n - 1].core, hi = lo;
    for (int j = n - (kPeriods + 1) * k; j < n; ++j) {
      lo = lo.cwiseMin(returns_[j].lo);
      hi = hi.cwiseMax(returns_[j].hi);
    }
    const double scale = std::max(hi.cwiseAbs().maxCoeff(), lo.cwiseAbs().maxCoeff());
    const double size = (hi - lo).maxCoeff() + 1e-6 * scale;
    auto miss = [&](int a, int b) {
      return (returns_[a].core - returns_[b].core).lpNorm<Eigen::Infinity>() / size;
    };
    double worst = 0, early = 0, late = 0;
    for (int j = n - kPeriods * k; j < n; ++j) {
      const double m = miss(j, j - k);
      worst = std::max(worst, m);
      if (j < n - (kPeriods - 1) * k) early = std::max(early, m);
      if (j >= n - k) late = std::max(late, m);
    }
    const double span = miss(n - 1, n - 1 - kPeriods * k);
    const bool settled = worst < kSettledMiss && span < kPeriods * kSettledMiss;
    const bool shrinking = worst < kShrinkingMiss && span < kPeriods * kShrinkingMiss &&
                           late <= std::pow(kContraction, kPeriods - 1) * early;
    if (settled || shrinking) {
      const double period = (returns_[n - 1].t - returns_[n - 1 - kPeriods * k].t) / kPeriods;
      return Identified{.kind = Attractor::kClosedOrbit, .time = t, .period = period, .returns = k};
    }
  }
  return std::nullopt;
}

std::optional<Identified> AttractorWatch::observe(double t0, const State& y0, const State& f0,
                                                  double t1, const State& y1, const State& f1,
                                                  const DenseState& stateAt) {
  const Core c = coreOf(y1);
  const double scale = std::max(1.0, c.lpNorm<Eigen::Infinity>());
  const double rate = coreOf(f1).lpNorm<Eigen::Infinity>();
  if (rate < kNearRate * scale && nearStableFixedPoint(c, scale))
    return Identified{.kind = Attractor::kFixedPoint, .time = t1};
  // Once the state leaves the neighbourhood of a rotation that failed the
  // test, a later approach is tested again.
  if (rate > 1e-5 * scale) rotationTried_ = false;
  if (symmetric_ && !rotationTried_) {
    const double v1 = c[0], v2 = c[1], s11 = c[2], s12 = c[3];
    const double dv1 = f1[FullModel::kV1], dv2 = f1[FullModel::kV2];
    const double ds11 = f1[FullModel::kS11], ds12 = f1[FullModel::kS12];
    // d/dt of |v|^2 / 2, |S|^2 / 2 and v.S.v: all 0 on a uniform rotation.
    const double speed = v1 * dv1 + v2 * dv2;
    const double shape = s11 * ds11 + s12 * ds12;
    const double coupling = ds11 * (v1 * v1 - v2 * v2) + 2 * ds12 * v1 * v2 +
                            2 * s11 * (v1 * dv1 - v2 * dv2) + 2 * s12 * (dv1 * v2 + v1 * dv2);
    const double s2 = scale * scale;
    if (std::hypot(v1, v2) > 1e-3 * scale && std::abs(speed) < kNearRate * s2 &&
        std::abs(shape) < kNearRate * s2 && std::abs(coupling) < kNearRate * s2 * scale) {
      rotationTried_ = true;
      if (stableRotation(y1, f1)) return Identified{.kind = Attractor::kRotation, .time = t1};
    }
  }
  lo_ = lo_.cwiseMin(c);
  hi_ = hi_.cwiseMax(c);
  if (!(speedRise(y0, f0) > 0.0 && speedRise(y1, f1) <= 0.0)) return std::nullopt;
  State at;
  const double t = locateMaximum(t0, t1, stateAt, at);
  returns_.push_back(
      {.t = t, .core = coreOf(at), .lo = lo_.cwiseMin(coreOf(at)), .hi = hi_.cwiseMax(coreOf(at))});
  lo_ = hi_ = coreOf(at);
  if (returns_.size() > static_cast<std::size_t>((kPeriods + 1) * kMaxReturns + 1))
    returns_.pop_front();
  return closedOrbit(t1);
}

}  // namespace spp::analysis
