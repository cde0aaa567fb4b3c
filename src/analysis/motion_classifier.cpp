#include "analysis/motion_classifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "analysis/analytic.h"
#include "model/angles.h"

namespace spp::analysis {
namespace {

using model::kPi;
using model::kTwoPi;

// Thresholds, each with its reason.
// v below this over the whole window: the motionless state (the decay to it
// is exponential, so a settled run is far below).
constexpr double kStillSpeed = 1e-6;
// phi, psi and v constant to this: a fixed point (straight motion).
constexpr double kFixedTolerance = 1e-6;
// Two returns to the Poincare section agree to this in (psi, v, s): the
// orbit repeats (sampling at 0.01 puts crossings within ~1e-5 of each other).
constexpr double kReturnTolerance = 1e-3;
// The orbit's extent in psi over the two halves of the window agrees to this
// fraction: a slowly decaying oscillation near a Hopf line does not.
constexpr double kHalvesTolerance = 0.01;
// Net drift below this fraction of the mean speed over whole periods: no drift.
constexpr double kDriftFraction = 1e-3;

double mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

std::pair<double, double> range(const std::vector<double>& x, std::size_t from, std::size_t to) {
  const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(from),
                                            x.begin() + static_cast<std::ptrdiff_t>(to));
  return {*lo, *hi};
}

std::vector<double> unwrap(const std::vector<double>& angle, double period) {
  std::vector<double> out(angle.size());
  for (std::size_t i = 0; i < angle.size(); ++i) {
    out[i] = i == 0 ? angle[0] : out[i - 1] + std::remainder(angle[i] - angle[i - 1], period);
  }
  return out;
}

// Upward crossings of a level, as fractional sample indices.
std::vector<double> crossings(const std::vector<double>& x, auto&& level) {
  std::vector<double> out;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - level(i - 1), b = x[i] - level(i);
    if (a < 0 && b >= 0) out.push_back(static_cast<double>(i - 1) + a / (a - b));
  }
  return out;
}

double interpolate(const std::vector<double>& x, double at) {
  const auto i = static_cast<std::size_t>(at);
  if (i + 1 >= x.size()) return x.back();
  return x[i] + (at - static_cast<double>(i)) * (x[i + 1] - x[i]);
}

}  // namespace

std::string_view toString(Motion m) {
  switch (m) {
    case Motion::kMotionless:
      return "motionless";
    case Motion::kStraight:
      return "straight";
    case Motion::kCircular:
      return "circular";
    case Motion::kCircularDrift:
      return "circular-drift";
    case Motion::kZigzag1:
      return "zigzag-1";
    case Motion::kZigzag2:
      return "zigzag-2";
    case Motion::kUnclassified:
      return "unclassified";
  }
  return "?";
}

Classification classifyTrajectory(const std::vector<TrajectorySample>& samples,
                                  const model::Parameters& parameters) {
  Classification c;
  if (const auto circle = freeCircularMotion(parameters)) c.omega0 = circle->omega0;
  if (samples.size() < 10) {
    c.reason = "too few samples";
    return c;
  }
  const std::size_t n = samples.size();
  std::vector<double> t(n), x(n), y(n), v(n), s(n), phiRaw(n), psiRaw(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = samples[i].t;
    x[i] = samples[i].x;
    y[i] = samples[i].y;
    v[i] = samples[i].v;
    s[i] = samples[i].s;
    phiRaw[i] = samples[i].phi;
    psiRaw[i] = samples[i].psi;
  }
  c.vMean = mean(v);
  c.sMean = mean(s);
  const auto [vLo, vHi] = range(v, 0, n);
  if (vHi < kStillSpeed) {
    c.motion = Motion::kMotionless;
    c.settled = true;
    return c;
  }
  const std::vector<double> phi = unwrap(phiRaw, kTwoPi), psi = unwrap(psiRaw, kPi);
  const auto [phiLo, phiHi] = range(phi, 0, n);
  const auto [psiLo, psiHi] = range(psi, 0, n);
  // psi is undefined where s = 0 (on the line h = h*, the body is round).
  const bool round = *c.sMean < kStillSpeed;
  if (phiHi - phiLo < kFixedTolerance && (round || psiHi - psiLo < kFixedTolerance) &&
      vHi - vLo < kFixedTolerance) {
    c.motion = Motion::kStraight;
    c.settled = true;
    c.phi = model::wrap(phi.back(), kTwoPi);
    c.psi = model::wrap(psi.back(), kPi);
    // n against v: psi near 0 (or pi) parallel, near pi/2 perpendicular.
    c.elongation = std::cos(2.0 * *c.psi) > 0.0 ? "parallel" : "perpendicular";
    return c;
  }

  // Not settled while the orbit's size differs between the two halves.
  const auto [aLo, aHi] = range(psi, 0, n / 2);
  const auto [bLo, bHi] = range(psi, n / 2, n);
  const double sizeA = aHi - aLo, sizeB = bHi - bLo;
  if (std::abs(sizeA - sizeB) > kHalvesTolerance * std::max(sizeA, sizeB) + kFixedTolerance) {
    c.reason = "the orbit still changes size";
    return c;
  }

  // The Poincare section: for a winding phi, each full turn; otherwise each
  // upward crossing of phi's mid-range.
  const double turns = (phi.back() - phi.front()) / kTwoPi;
  const bool winds = std::abs(turns) > 1.5 && (phiHi - phiLo) > 3 * kTwoPi;
  const double sign = turns >= 0 ? 1.0 : -1.0;
  std::vector<double> section;
  if (winds) {
    std::vector<double> signedPhi(n);
    for (std::size_t i = 0; i < n; ++i) signedPhi[i] = sign * (phi[i] - phi[0]);
    for (double level = kTwoPi; level < signedPhi.back(); level += kTwoPi) {
      const auto found = crossings(signedPhi, [&](std::size_t) { return level; });
      if (!found.empty()) section.push_back(found.front());
    }
  } else {
    const double mid = 0.5 * (phiLo + phiHi);
    section = crossings(phi, [&](std::size_t) { return mid; });
  }
  if (section.size() < 4) {
    c.reason = "fewer than four returns to the Poincare section in the window";
    return c;
  }
  // The period: the fewest returns after which (psi, v, s) repeats.
  auto stateAt = [&](double at) {
    return std::array<double, 3>{model::wrap(interpolate(psi, at), kPi), interpolate(v, at),
                                 interpolate(s, at)};
  };
  std::optional<std::size_t> returns;
  for (std::size_t k = 1; k + 1 < section.size() && !returns; ++k) {
    bool repeats = true;
    for (std::size_t i = 0; i + k < section.size() && repeats; ++i) {
      const auto a = stateAt(section[i]), b = stateAt(section[i + k]);
      const double dpsi = std::abs(std::remainder(a[0] - b[0], kPi));
      repeats = dpsi < kReturnTolerance && std::abs(a[1] - b[1]) < kReturnTolerance &&
                std::abs(a[2] - b[2]) < kReturnTolerance;
    }
    if (repeats) returns = k;
  }
  if (!returns) {
    c.reason = "the orbit does not repeat (quasi-periodic, chaotic or not settled)";
    c.settled = true;  // sizes agree: longer runs are unlikely to help
    return c;
  }
  const std::size_t k = *returns;
  // Whole periods only, from the first return to the last one a whole number
  // of periods later.
  const std::size_t periods = (section.size() - 1) / k;
  const double from = section.front(), to = section[periods * k];
  const double dt = t[1] - t[0];
  c.periodic = true;
  c.settled = true;
  c.period = (to - from) * dt / static_cast<double>(periods);
  c.omega = kTwoPi / *c.period;
  const double driftX = interpolate(x, to) - interpolate(x, from);
  const double driftY = interpolate(y, to) - interpolate(y, from);
  const double driftSpeed = std::hypot(driftX, driftY) / ((to - from) * dt);

  if (winds) {
    if (driftSpeed < kDriftFraction * *c.vMean) {
      c.motion = Motion::kCircular;
    } else {
      c.motion = Motion::kCircularDrift;
      // Folded by the left-right mirror into (-pi/2, pi/2).
      c.eta = std::atan2(driftY, std::abs(driftX));
    }
    return c;
  }
  // Zigzags: psi maxima per period, 1 for zigzag-1 and 3 for zigzag-2 (the
  // independent check found a wide margin; phi maxima do not separate them).
  int maxima = 0;
  for (auto i = static_cast<std::size_t>(std::ceil(from)); i + 1 < n && static_cast<double>(i) < to;
       ++i) {
    maxima += psi[i] > psi[i - 1] && psi[i] >= psi[i + 1];
  }
  const double perPeriod = static_cast<double>(maxima) / static_cast<double>(periods);
  if (std::abs(perPeriod - 1.0) < 0.25) {
    c.motion = Motion::kZigzag1;
  } else if (std::abs(perPeriod - 3.0) < 0.25) {
    c.motion = Motion::kZigzag2;
  } else {
    char why[96];
    std::snprintf(why, sizeof why, "a closed loop with %.2f psi maxima a period", perPeriod);
    c.reason = why;
  }
  return c;
}

}  // namespace spp::analysis
