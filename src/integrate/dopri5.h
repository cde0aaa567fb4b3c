#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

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

// Adaptive Dormand-Prince 5(4) with Hairer's fourth-order dense output (the
// coefficients of his DOPRI5 code), so that samples fall at exact times while
// the step sizes stay free of them: the same scene gives the same trajectory
// whatever the sampling interval. The sink is called as in integrateRk4.
//
// Hand-written rather than Boost.Odeint's runge_kutta_dopri5 dense-output
// stepper: that one needs a state algebra for Eigen fixed-size vectors, takes
// its own error norm (max instead of RMS) and cannot flag a runaway state on
// each accepted step, which spp needs for exit code 3; the whole method is the
// eighty lines below.
template <class Model, class Sink>
StepStatistics integrateDopri5(const Model& model, typename Model::State y, double t0,
                               const Dopri5Settings& settings, const SampleClock& clock,
                               Sink&& sink) {
  using State = typename Model::State;
  // Butcher tableau.
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  // Fifth- minus fourth-order weights: the local error estimate.
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  // Dense output.
  constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                   d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                   d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
  (void)c2, (void)c3, (void)c4, (void)c5;  // autonomous equations: stage times unused

  StepStatistics stats;
  std::int64_t next = 0;
  while (next < clock.count() && clock.time(next) <= t0) sink.sample(clock.time(next++), y);
  if (next == clock.count()) return stats;

  const double tEnd = clock.last();
  State k1, k2, k3, k4, k5, k6, k7, tmp, y1, err;
  State r2, r3, r4, r5;
  model.derivative(y, k1);
  ++stats.evaluations;
  double t = t0;
  double h = std::min(settings.firstStep, settings.maxStep);
  bool lastRejected = false;

  while (next < clock.count()) {
    const bool finalStep = t + h >= tEnd;
    if (finalStep) h = tEnd - t;
    tmp.noalias() = y + h * (a21 * k1);
    model.derivative(tmp, k2);
    tmp.noalias() = y + h * (a31 * k1 + a32 * k2);
    model.derivative(tmp, k3);
    tmp.noalias() = y + h * (a41 * k1 + a42 * k2 + a43 * k3);
    model.derivative(tmp, k4);
    tmp.noalias() = y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    model.derivative(tmp, k5);
    tmp.noalias() = y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    model.derivative(tmp, k6);
    y1.noalias() = y + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    model.derivative(y1, k7);
    stats.evaluations += 6;

    err.noalias() = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double sum = 0.0;
    for (int i = 0; i < y.size(); ++i) {
      const double size = Model::isUnbounded(i) ? 1.0 : std::max(std::abs(y[i]), std::abs(y1[i]));
      const double ratio = err[i] / (settings.atol + settings.rtol * size);
      sum += ratio * ratio;
    }
    const double norm = std::sqrt(sum / static_cast<double>(y.size()));

    if (!(norm <= 1.0)) {
      // Rejected (or NaN): shrink and retry, never growing right after a rejection.
      ++stats.rejected;
      lastRejected = true;
      h *= std::isfinite(norm) ? std::max(0.2, 0.9 * std::pow(norm, -0.2)) : 0.1;
      if (!(h > 1e-14 * std::max(1.0, std::abs(t)))) {
        throw NumericalFailure("the adaptive step size collapsed (the equations are singular here)",
                               t, toVector(y));
      }
      continue;
    }
    ++stats.accepted;
    if (!Model::isRegular(y1)) {
      throw NumericalFailure("the state stopped being finite or ran away", t + h, toVector(y1));
    }

    const double t1 = finalStep ? tEnd : t + h;
    if (next < clock.count() && clock.time(next) <= t1) {
      r2 = y1 - y;
      r3 = h * k1 - r2;
      r4 = r2 - h * k7 - r3;
      r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
      while (next < clock.count() && clock.time(next) <= t1) {
        const double ts = clock.time(next++);
        const double th = (ts - t) / h, th1 = 1.0 - th;
        tmp.noalias() = y + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5)));
        sink.sample(ts, tmp);
      }
    }

    const double grow = norm > 0.0 ? 0.9 * std::pow(norm, -0.2) : 5.0;
    const double factor = lastRejected ? std::min(1.0, grow) : std::clamp(grow, 0.2, 5.0);
    lastRejected = false;
    t = t1;
    y = y1;
    k1 = k7;  // first same as last
    h = std::min(h * factor, settings.maxStep);
    sink.stepped(t);
  }
  return stats;
}

}  // namespace spp::integrate
