#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "integrate/rk4.h"
#include "model/full_model.h"
#include "model/parameters.h"
#include "simulation/run.h"

// What continuation says of an orbit, checked against direct simulation of
// the (v, S) equations: the state a long run settles to, the flow by a
// fine RK4, an orbit's return time, its monodromy's leading multiplier by
// finite differences of that flow, and the growth of a perturbation.
namespace spp::test {

// The state at t = `transient` from v = (vx, vy), S = (sx, 0).
inline model::FullModel::Core settled(const model::Parameters& p, double vx, double vy, double sx,
                                      double transient = 1000.0) {
  simulation::RunSpec run;
  run.parameters = p;
  run.initial.v = {vx, vy};
  run.initial.S = {sx, 0.0};
  run.time.transient = transient;
  run.time.duration = 0.0;
  model::FullModel::Core state;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) { state << s.v1, s.v2, s.s11, s.s12; };
  simulation::run(run, 1.0, callbacks);
  return state;
}

// Direct simulation of the (v, S) equations by RK4 with a step far below
// the shooting's (1/2000 against 1/200 a unit of time), so that it checks
// the shooting rather than repeating it.
constexpr double kFineSteps = 2000.0;
using Core = model::FullModel::Core;

inline Core flow(const model::FullModel& m, const Core& u, double t) {
  const auto steps = static_cast<long>(std::ceil(std::abs(t) * kFineSteps));
  const double dt = t / static_cast<double>(std::max(steps, 1L));
  model::FullModel::State y, f, next;
  y << 0.0, 0.0, u;
  for (long k = 0; k < steps; ++k) {
    m.derivative(y, f);
    integrate::rk4Step(m, y, f, dt, next);
    y = next;
  }
  return y.tail<4>();
}

// The return time to the section through u0 normal to the flow there:
// the first crossing (in the flow's direction) after `after` of a period,
// bracketed by steps of 0.01 and bisected. Half a period passes the other
// crossings of the papers' zigzag-1 and symmetric zigzag-2; an orbit that
// crosses its section again later in its period needs more.
inline double returnTime(const model::FullModel& m, const Core& u0, double period,
                         double after = 0.5) {
  const Core normal = m.coreDerivative(u0);
  auto side = [&](const Core& u) { return normal.dot(u - u0); };
  double t = after * period;
  Core u = flow(m, u0, t);
  for (;;) {
    const Core next = flow(m, u, 0.01);
    if (side(u) < 0.0 && side(next) >= 0.0) break;
    u = next;
    t += 0.01;
  }
  double lo = 0.0, hi = 0.01;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (side(flow(m, u, mid)) < 0.0 ? lo : hi) = mid;
  }
  return t + 0.5 * (lo + hi);
}

// The nontrivial multiplier of largest modulus, of the monodromy by
// central differences of the direct flow, and its eigenvector.
struct Dominant {
  std::complex<double> multiplier;
  Core direction;
};
inline Dominant dominantMultiplier(const model::FullModel& m, const Core& u0, double period) {
  Eigen::Matrix4d monodromy;
  for (int i = 0; i < 4; ++i) {
    const Core h = 1e-6 * Core::Unit(i);
    monodromy.col(i) = (flow(m, u0 + h, period) - flow(m, u0 - h, period)) / 2e-6;
  }
  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(monodromy);
  const Core f = m.coreDerivative(u0).normalized();
  int largest = -1;
  for (int i = 0; i < 4; ++i) {
    // Not the trivial one, the flow's own (its eigenvector along f).
    const Core w = eigen.eigenvectors().col(i).real().normalized();
    if (std::abs(eigen.eigenvalues()[i] - 1.0) < 1e-4 && std::abs(w.dot(f)) > 0.99) continue;
    if (largest < 0 || std::abs(eigen.eigenvalues()[i]) > std::abs(eigen.eigenvalues()[largest]))
      largest = i;
  }
  return {eigen.eigenvalues()[largest], eigen.eigenvectors().col(largest).real().normalized()};
}

// Gravity's mirror x -> -x as signs of (v1, v2, S11, S12).
inline const Core kMirrorX{-1.0, 1.0, 1.0, -1.0};

// How far the orbit through u0 is from being its own mirror image half a
// period on: |sigma phi_{T/2}(u0) - u0|, 0 on the symmetric zigzag-2.
inline double mirrorMiss(const model::FullModel& m, const Core& u0, double period,
                         const Core& sigma = kMirrorX) {
  return (sigma.cwiseProduct(flow(m, u0, 0.5 * period)) - u0).norm();
}

// The half-period map sigma phi_{T/2}'s real multiplier nearest -1, its
// Jacobian by central differences of the direct flow: -1 at a pitchfork of
// cycles that breaks the mirror (the full period's multiplier +1).
inline double halfMapMultiplierNearMinusOne(const model::FullModel& m, const Core& u0,
                                            double period, const Core& sigma = kMirrorX) {
  Eigen::Matrix4d half;
  for (int i = 0; i < 4; ++i) {
    const Core h = 1e-6 * Core::Unit(i);
    half.col(i) =
        sigma.cwiseProduct(flow(m, u0 + h, 0.5 * period) - flow(m, u0 - h, 0.5 * period)) / 2e-6;
  }
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::Matrix4d>(half).eigenvalues();
  double nearest = NAN;
  for (int i = 0; i < 4; ++i) {
    if (std::abs(lambda[i].imag()) > 1e-9) continue;
    if (!(std::abs(lambda[i].real() + 1.0) >= std::abs(nearest + 1.0))) nearest = lambda[i].real();
  }
  return nearest;
}

// Perturbed by `size` along the eigenvector of the multiplier of largest
// modulus (the monodromy by finite differences of the direct flow), the
// orbit's distance from itself across the flow, its largest over the last
// tenth of `periods` (at most 5) against the first: the growth a period
// that ratio implies, > 1 where it grows, < 1 where it decays.
inline double growthPerPeriod(const model::FullModel& m, const Core& u0, double period,
                              double size = 1e-4, int periods = 50) {
  const Core f = m.coreDerivative(u0).normalized();
  Core u = u0 + size * dominantMultiplier(m, u0, period).direction;
  auto across = [&](const Core& x) {
    const Core d = x - u0;
    return (d - d.dot(f) * f).norm();
  };
  double early = 0.0, late = 0.0;
  const int window = std::min(5, periods / 10);
  for (int k = 0; k <= periods; ++k) {
    if (k <= window) early = std::max(early, across(u));
    if (k >= periods - window) late = std::max(late, across(u));
    u = flow(m, u, period);
  }
  return std::pow(late / early, 1.0 / (periods - window));
}

}  // namespace spp::test
