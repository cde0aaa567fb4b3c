#include "analysis/motion_classifier.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "analysis/analytic.h"
#include "analysis/phase_fixed_points.h"
#include "model/angles.h"
#include "model/forces.h"
#include "model/reduced_model.h"

namespace spp::analysis {
namespace {

using model::kPi;
using model::kTwoPi;

// ---------------------------------------------------------------------------
// Thresholds, each with its reason. "Relative" means: to the orbit's own
// extent in that variable, or to its mean speed / mean deformation.

// v below this over the whole window: the motionless state. Absolute, since
// the state it names has no speed to be relative to: the motionless state is
// reached exponentially (rate |gamma + h B / |b||), so a settled run is far
// below (1e-20 or 0), and a straight motion this slow exists only within
// 1e-12 of the pitchfork line (v_pf^2 is linear in h - h_p).
constexpr double kStillSpeed = 1e-6;

// The amplitude floor: radians for phi and psi, a fraction of the mean for v
// and s. The integrator keeps the state to rtol = 1e-9, and a settled fixed
// point wobbles by about 1e-10; 1e-6 is four decades above that noise and
// far below any oscillation a grid resolves (near a Hopf line the amplitude
// grows as the square root of the distance to it: 1e-6 rad is 1e-12 away).
// Whatever stays below the floor in both phi and psi is never periodic.
constexpr double kFloor = 1e-6;

// s below this: the body is round (b = 0, or the line h = h*) and psi is
// undefined. The integrator keeps S to about 1e-12 absolute, so the axis n is
// known to 1e-12 / s rad: at s = 1e-6 no better than the angle floor.
constexpr double kRoundShape = 1e-6;

// Two returns to the Poincare section agree to this fraction of the orbit's
// extent in each of psi, v and s (plus the floor): sampling every 0.01 puts
// the crossings, by linear interpolation, within about 1e-5 of the orbit's
// size, while a quasi-periodic orbit misses by a sizeable part of it.
constexpr double kReturnTolerance = 1e-3;

// The oscillation's amplitude changing by more than this fraction between the
// window's first and last quarters, monotonically through all four: still
// decaying (or growing), not settled. A settled orbit's extremes are sampled
// to (omega dt)^2 / 8, below 1e-5; on a Hopf or pitchfork line the amplitude
// falls as t^(-1/2): by 10 % between the quarters of [1500, 2000], by 1.5 %
// still in [12000, 12500]. Also the least fall of v that counts as a decay to
// rest.
constexpr double kDecayTolerance = 1e-3;

// No period, but the distance between returns of the best period falls below
// this fraction from the window's first third to its last: still converging
// onto a closed orbit (quasi-periodic orbits keep their misses).
constexpr double kConverging = 0.5;

// Net drift below this fraction of the mean speed, over whole periods: no
// drift (circular, eta null). The position after whole periods is known to
// about 1e-8 of the path, and the drift grows with g: at gamma = 3,
// kappa = 0.75 it is 4e-2 of the speed at g = 0.1 and 7e-3 at g = 0.02.
constexpr double kDriftFraction = 1e-3;

// A count (windings, psi maxima a period) is the whole number within this.
constexpr double kCountTolerance = 0.25;

// ---------------------------------------------------------------------------
// The samples as series, phi unwrapped over 2 pi and psi over pi.

struct Series {
  std::vector<double> t, x, y, v, s, phi, psi;
  std::size_t n = 0;
  double dt = 0;
  // Sample index of the quarter boundaries: quarter q is [at(q), at(q + 1)].
  std::size_t at(int q) const { return static_cast<std::size_t>(q) * (n - 1) / 4; }
  double quarterDuration() const { return t[at(1)] - t[at(0)]; }
};

std::vector<double> unwrap(const std::vector<double>& angle, double period) {
  std::vector<double> out(angle.size());
  for (std::size_t i = 0; i < angle.size(); ++i) {
    out[i] = i == 0 ? angle[0] : out[i - 1] + model::remainderOf(angle[i] - angle[i - 1], period);
  }
  return out;
}

Series toSeries(const std::vector<TrajectorySample>& samples) {
  Series series;
  series.n = samples.size();
  std::vector<double> phi, psi;
  for (auto* x : {&series.t, &series.x, &series.y, &series.v, &series.s, &phi, &psi})
    x->reserve(series.n);
  for (const TrajectorySample& p : samples) {
    series.t.push_back(p.t);
    series.x.push_back(p.x);
    series.y.push_back(p.y);
    series.v.push_back(p.v);
    series.s.push_back(p.s);
    phi.push_back(p.phi);
    psi.push_back(p.psi);
  }
  series.phi = unwrap(phi, kTwoPi);
  series.psi = unwrap(psi, kPi);
  series.dt = series.t[1] - series.t[0];
  return series;
}

struct Range {
  double lo = 0, hi = 0;
  double size() const { return hi - lo; }
};

Range rangeOf(const std::vector<double>& x, std::size_t from, std::size_t to) {
  const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(from),
                                            x.begin() + static_cast<std::ptrdiff_t>(to) + 1);
  return {*lo, *hi};
}

double meanOf(const std::vector<double>& x, std::size_t from, std::size_t to) {
  return std::accumulate(x.begin() + static_cast<std::ptrdiff_t>(from),
                         x.begin() + static_cast<std::ptrdiff_t>(to) + 1, 0.0) /
         static_cast<double>(to - from + 1);
}

double interpolate(const std::vector<double>& x, double at) {
  const auto i = static_cast<std::size_t>(at);
  if (i + 1 >= x.size()) return x.back();
  return x[i] + (at - static_cast<double>(i)) * (x[i + 1] - x[i]);
}

// The orbit's own sizes over the window, and what counts as constant.
struct Orbit {
  double vMean = 0, sMean = 0;
  bool round = false;  // s ~ 0: psi undefined
  Range phi, psi, v, s;
  bool phiStill() const { return phi.size() < kFloor; }
  bool psiStill() const { return round || psi.size() < kFloor; }
  bool vStill() const { return v.size() < kFloor * vMean; }
  bool sStill() const { return round || s.size() < kFloor * sMean; }
};

Orbit measure(const Series& series) {
  Orbit o;
  o.vMean = meanOf(series.v, 0, series.n - 1);
  o.sMean = meanOf(series.s, 0, series.n - 1);
  o.phi = rangeOf(series.phi, 0, series.n - 1);
  o.psi = rangeOf(series.psi, 0, series.n - 1);
  o.v = rangeOf(series.v, 0, series.n - 1);
  o.s = rangeOf(series.s, 0, series.n - 1);
  o.round = o.s.hi < kRoundShape;
  return o;
}

// ---------------------------------------------------------------------------
// Decay: a quantity measured in each quarter of the window.

using Quarters = std::array<double, 4>;

bool falls(const Quarters& d) { return d[0] > d[1] && d[1] > d[2] && d[2] > d[3]; }
bool rises(const Quarters& d) { return d[0] < d[1] && d[1] < d[2] && d[2] < d[3]; }

// Whether d (a distance to a fixed point, or an oscillation's amplitude),
// falling through the quarters by more than kDecayTolerance, is on its way to
// 0 rather than to a finite value. Fits the normal form of the bifurcations
// met here (pitchfork with d = v, Hopf with d = amplitude),
//   d ln d / dt = sigma - c d^2,
// to the three quarter-to-quarter rates: sigma < 0 decays exponentially,
// sigma = 0 as t^(-1/2) (on the line), sigma > 0 settles at d^2 = sigma / c.
// Near a finite limit sigma is many times the rate itself; decays to 0 have
// sigma <= 0 (up to the fit's error, hence half the rate).
bool headsToZero(const Quarters& d, double quarter) {
  if (!falls(d) || d[0] - d[3] <= kDecayTolerance * d[0]) return false;
  if (d[3] <= 0.0) return true;
  std::array<double, 3> x{}, y{};
  for (int k = 0; k < 3; ++k) {
    x[k] = d[k] * d[k + 1];
    y[k] = std::log(d[k + 1] / d[k]) / quarter;
  }
  const double xMean = (x[0] + x[1] + x[2]) / 3, yMean = (y[0] + y[1] + y[2]) / 3;
  double sxx = 0, sxy = 0;
  for (int k = 0; k < 3; ++k) {
    sxx += (x[k] - xMean) * (x[k] - xMean);
    sxy += (x[k] - xMean) * (y[k] - yMean);
  }
  const double sigma = sxx > 0 ? yMean - sxy / sxx * xMean : yMean;
  return sigma <= 0.5 * std::abs(yMean);
}

// The oscillation's amplitude in each quarter: the largest of psi's, v's and
// s's (and phi's when it swings), each relative to its scale (radians, the
// mean speed, the mean deformation), counting only those above the floor.
Quarters quarterAmplitudes(const Series& series, const Orbit& o, bool withPhi) {
  Quarters a{};
  for (int q = 0; q < 4; ++q) {
    const std::size_t from = series.at(q), to = series.at(q + 1);
    if (withPhi && !o.phiStill()) a[q] = std::max(a[q], rangeOf(series.phi, from, to).size());
    if (!o.psiStill()) a[q] = std::max(a[q], rangeOf(series.psi, from, to).size());
    if (!o.vStill()) a[q] = std::max(a[q], rangeOf(series.v, from, to).size() / o.vMean);
    if (!o.sStill()) a[q] = std::max(a[q], rangeOf(series.s, from, to).size() / o.sMean);
  }
  return a;
}

// Whether the oscillation in every variable above the floor (phi, psi, v,
// s) shrinks through the four quarters: a loop contracting onto its centre,
// not an irregular orbit whose largest excursion happens to fall.
bool everyAmplitudeFalls(const Series& series, const Orbit& o) {
  auto fallsIn = [&](const std::vector<double>& x) {
    Quarters a{};
    for (int q = 0; q < 4; ++q) a[q] = rangeOf(x, series.at(q), series.at(q + 1)).size();
    return falls(a);
  };
  return (o.phiStill() || fallsIn(series.phi)) && (o.psiStill() || fallsIn(series.psi)) &&
         (o.vStill() || fallsIn(series.v)) && (o.sStill() || fallsIn(series.s));
}

enum class Trend { kSteady, kDecaying, kGrowing };

Trend trendOf(const Quarters& a) {
  if (falls(a) && a[0] - a[3] > kDecayTolerance * a[0]) return Trend::kDecaying;
  if (rises(a) && a[3] - a[0] > kDecayTolerance * a[3]) return Trend::kGrowing;
  return Trend::kSteady;
}

// Straight at (phi, psi): psi and the elongation only where the body has an
// axis.
void setStraight(Classification& c, double phi, double psi, const Orbit& o) {
  c.motion = Motion::kStraight;
  c.phi = model::wrap(phi, kTwoPi);
  if (o.round) return;
  c.psi = model::wrap(psi, kPi);
  // n against v: psi near 0 (or pi) parallel, near pi/2 perpendicular.
  c.elongation = std::cos(2.0 * *c.psi) > 0.0 ? "parallel" : "perpendicular";
}

// ---------------------------------------------------------------------------
// The criteria.

// phi and psi constant (below the angle floor): the direction of motion and
// the body's axis are fixed. Straight when v and s are constant too;
// otherwise v is still on its way to a fixed point, which is named (the
// motionless state when v heads to 0, else a straight motion) with
// settled = false.
Classification fixedDirection(const Series& series, const Orbit& o, Classification c) {
  if (o.vStill() && o.sStill()) {
    setStraight(c, series.phi.back(), series.psi.back(), o);
    c.settled = true;
    return c;
  }
  // The distance still to go: in v when it moves (to rest, or to a speed),
  // else in s alone (the shape still relaxing at a constant speed).
  const std::vector<double>& moving = o.vStill() ? series.s : series.v;
  Quarters d{};
  for (int q = 0; q < 4; ++q) d[q] = meanOf(moving, series.at(q), series.at(q + 1));
  if (!falls(d) && !rises(d)) {
    c.reason = "v or s varies, not monotonically, while the direction stays fixed";
    return c;
  }
  char why[160];
  if (!o.vStill() && headsToZero(d, series.quarterDuration())) {
    c.motion = Motion::kMotionless;
    std::snprintf(why, sizeof why,
                  "still decaying to rest: v falls from %.3g to %.3g over the window",
                  series.v.front(), series.v.back());
  } else {
    setStraight(c, series.phi.back(), series.psi.back(), o);
    std::snprintf(why, sizeof why,
                  "still settling on a straight motion: %s goes from %.6g to %.6g over the window",
                  o.vStill() ? "s" : "v", moving.front(), moving.back());
  }
  c.reason = why;
  return c;
}

// psi, v and s constant while phi turns at a constant rate: uniform circular
// motion (the free particle), a fixed point of (psi, v, s). Its rate is the
// frequency; no Poincare section is needed, which matters just above gamma_c
// where it turns only a few times a window. The quarters' advances agree to
// kDecayTolerance (a phi still relaxing to a fixed value does not).
std::optional<double> uniformRotation(const Series& series, const Orbit& o) {
  if (o.phiStill() || !o.psiStill() || !o.vStill() || !o.sStill()) return std::nullopt;
  Quarters advance{};
  for (int q = 0; q < 4; ++q) advance[q] = series.phi[series.at(q + 1)] - series.phi[series.at(q)];
  const auto [lo, hi] = std::minmax_element(advance.begin(), advance.end());
  if (*lo * *hi <= 0.0 || *hi - *lo > kDecayTolerance * std::max(std::abs(*lo), std::abs(*hi))) {
    return std::nullopt;
  }
  return (series.phi.back() - series.phi.front()) / (series.t.back() - series.t.front());
}

// Upward crossings of a level, as fractional sample indices.
std::vector<double> crossings(const std::vector<double>& x, double level) {
  std::vector<double> out;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - level, b = x[i] - level;
    if (a < 0 && b >= 0) out.push_back(static_cast<double>(i - 1) + a / (a - b));
  }
  return out;
}

// phi winds: at least about two net turns in the window (a loop that swings
// back has none).
bool winds(const Series& series, const Orbit& o) {
  const double turns = (series.phi.back() - series.phi.front()) / kTwoPi;
  return std::abs(turns) > 1.5 && o.phi.size() > 3 * kTwoPi;
}

// The Poincare section: for a winding phi, each full turn (its first crossing
// of each multiple of 2 pi); otherwise each upward crossing of phi's
// mid-range.
std::vector<double> poincareSection(const Series& series, const Orbit& o, bool winding) {
  if (!winding) return crossings(series.phi, 0.5 * (o.phi.lo + o.phi.hi));
  const double sign = series.phi.back() >= series.phi.front() ? 1.0 : -1.0;
  std::vector<double> signedPhi(series.n);
  for (std::size_t i = 0; i < series.n; ++i) signedPhi[i] = sign * (series.phi[i] - series.phi[0]);
  std::vector<double> section;
  for (double level = kTwoPi; level < signedPhi.back(); level += kTwoPi) {
    const auto found = crossings(signedPhi, level);
    if (!found.empty()) section.push_back(found.front());
  }
  return section;
}

// How far two returns are apart in (psi, v, s), in units of the tolerance:
// below 1 they repeat.
struct ReturnMetric {
  const Series& series;
  const Orbit& o;
  double psiTolerance, vTolerance, sTolerance;

  ReturnMetric(const Series& of, const Orbit& orbit)
      : series(of),
        o(orbit),
        psiTolerance(kReturnTolerance * orbit.psi.size() + kFloor),
        vTolerance(kReturnTolerance * orbit.v.size() + kFloor * orbit.vMean),
        sTolerance(kReturnTolerance * orbit.s.size() + kFloor * orbit.sMean) {}

  double operator()(double a, double b) const {
    double d = std::max(std::abs(interpolate(series.v, a) - interpolate(series.v, b)) / vTolerance,
                        std::abs(interpolate(series.s, a) - interpolate(series.s, b)) / sTolerance);
    if (!o.round) {
      d = std::max(d, std::abs(std::remainder(
                          interpolate(series.psi, a) - interpolate(series.psi, b), kPi)) /
                          psiTolerance);
    }
    return d;
  }
};

struct Returns {
  std::optional<std::size_t> k;  // returns a period
  bool drifting = false;         // successive periods agree, the window's ends do not
  bool converging = false;       // no period, but the misses shrink
};

// The period: the fewest returns k after which (psi, v, s) repeats, at every
// return of the window; and the first return against the last one a whole
// number of periods later (a slow drift passes the first test, not this).
Returns returnMap(const std::vector<double>& section, const ReturnMetric& distance) {
  Returns r;
  double bestMiss = INFINITY;
  std::size_t best = 1;
  for (std::size_t k = 1; k + 1 < section.size(); ++k) {
    double miss = 0;
    for (std::size_t i = 0; i + k < section.size(); ++i) {
      miss = std::max(miss, distance(section[i], section[i + k]));
    }
    if (miss < 1.0) {
      r.k = k;
      const std::size_t last = (section.size() - 1) / k * k;
      r.drifting = distance(section.front(), section[last]) >= 1.0;
      return r;
    }
    if (miss < bestMiss) {
      bestMiss = miss;
      best = k;
    }
  }
  // No period: converging when the best candidate's misses shrink.
  std::vector<double> misses;
  for (std::size_t i = 0; i + best < section.size(); ++i) {
    misses.push_back(distance(section[i], section[i + best]));
  }
  const std::size_t third = std::max<std::size_t>(1, misses.size() / 3);
  const double early = *std::max_element(misses.begin(), misses.begin() + third);
  const double late = *std::max_element(misses.end() - third, misses.end());
  r.converging = late < kConverging * early;
  return r;
}

// Winding number of the stretch [from, to] (fractional sample indices) of the
// (phi, psi) curve around a point.
double windingAround(const Series& series, double from, double to, double phi0, double psi0) {
  auto angle = [&](double at) {
    return std::atan2(interpolate(series.psi, at) - psi0, interpolate(series.phi, at) - phi0);
  };
  double total = 0, previous = angle(from);
  for (auto i = static_cast<std::size_t>(std::ceil(from)); static_cast<double>(i) < to; ++i) {
    const double a = angle(static_cast<double>(i));
    total += model::remainderOf(a - previous, kTwoPi);
    previous = a;
  }
  total += model::remainderOf(angle(to) - previous, kTwoPi);
  return total / kTwoPi;
}

// Whether the loop over one period [from, to] goes once around a straight
// fixed point: a fixed point of the reduced equations (the same (phi, psi) as
// the full model's, where dv/dt = ds/dt = 0) that is not a saddle, in its
// copy nearest the loop's centre.
bool aroundStraightFixedPoint(const Series& series, double from, double to,
                              const model::Parameters& parameters) {
  const auto i0 = static_cast<std::size_t>(from), i1 = static_cast<std::size_t>(to);
  const double phiCentre = meanOf(series.phi, i0, i1), psiCentre = meanOf(series.psi, i0, i1);
  for (const PhaseFixedPoint& p : findPhaseFixedPoints(model::ReducedModel(parameters), 16, 8)) {
    if (p.stability == Stability::kSaddle) continue;
    const double phi0 = p.phi + kTwoPi * std::round((phiCentre - p.phi) / kTwoPi);
    const double psi0 = p.psi + kPi * std::round((psiCentre - p.psi) / kPi);
    const double w = windingAround(series, from, to, phi0, psi0);
    if (std::abs(std::abs(w) - 1.0) < kCountTolerance) return true;
  }
  return false;
}

// Maxima of psi a period, over whole periods [from, to]: turning points that
// stand out by more than the loop's return tolerance (smaller wiggles are
// not resolved by the criteria that made it periodic). Counted with
// hysteresis on the closed loop, run twice so the count does not depend on
// where the section cut it.
double psiMaximaPerPeriod(const Series& series, double from, double to, std::size_t periods,
                          const Orbit& o) {
  const double hysteresis = std::max(kFloor, kReturnTolerance * o.psi.size());
  const auto i0 = static_cast<std::size_t>(std::ceil(from));
  const auto i1 = static_cast<std::size_t>(std::floor(to));
  int maxima = 0;
  bool rising = true;
  double extreme = series.psi[i0];
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = i0; i <= i1; ++i) {
      const double p = series.psi[i];
      if (rising) {
        if (p > extreme) {
          extreme = p;
        } else if (p < extreme - hysteresis) {
          maxima += pass;  // a maximum, counted on the second pass
          rising = false;
          extreme = p;
        }
      } else if (p < extreme) {
        extreme = p;
      } else if (p > extreme + hysteresis) {
        rising = true;
        extreme = p;
      }
    }
  }
  return static_cast<double>(maxima) / static_cast<double>(periods);
}

// A periodic orbit named: circular or circular-drift when it winds once a
// period; zigzag-1 or zigzag-2 when it is a loop with phi in a range
// narrower than 2 pi around a straight fixed point, with one or three psi
// maxima a period; otherwise unclassified (periodic, with its period).
void nameOrbit(Classification& c, const Series& series, const Orbit& o, bool winding, double from,
               double to, std::size_t periods, std::size_t k, const model::Parameters& parameters,
               const model::ForceTerms& forces) {
  char why[160];
  if (winding) {
    if (k != 1) {
      std::snprintf(why, sizeof why, "a winding orbit that repeats only after %zu turns", k);
      c.reason = why;
      return;
    }
    const double driftX = interpolate(series.x, to) - interpolate(series.x, from);
    const double driftY = interpolate(series.y, to) - interpolate(series.y, from);
    const double driftSpeed = std::hypot(driftX, driftY) / ((to - from) * series.dt);
    if (driftSpeed < kDriftFraction * o.vMean) {
      c.motion = Motion::kCircular;
    } else {
      c.motion = Motion::kCircularDrift;
      c.eta = driftAngle(driftX, driftY, forces);
    }
    return;
  }
  // A zigzag is a loop: phi swings back within less than a turn (a wider
  // swing, 4 maxima of v a period, is a mixture of circling and zigzag), and
  // psi closes too (a psi that turns over is no loop in the phi-psi plane).
  if (o.phi.size() >= kTwoPi) {
    std::snprintf(why, sizeof why,
                  "a closed orbit whose phi swings over %.2f rad (more than 2 pi) without winding",
                  o.phi.size());
    c.reason = why;
    return;
  }
  if (std::abs(interpolate(series.psi, to) - interpolate(series.psi, from)) > 0.5 * kPi) {
    c.reason = "a closed orbit along which psi turns over";
    return;
  }
  const double onePeriod = from + (to - from) / static_cast<double>(periods);
  if (o.round || !aroundStraightFixedPoint(series, from, onePeriod, parameters)) {
    c.reason = "a closed loop that does not go once around a straight fixed point";
    return;
  }
  // Zigzags: psi maxima per period, 1 for zigzag-1 and 3 for zigzag-2 (phi
  // maxima do not separate them: one a period for both).
  const double maxima = psiMaximaPerPeriod(series, from, to, periods, o);
  if (std::abs(maxima - 1.0) < kCountTolerance) {
    c.motion = Motion::kZigzag1;
  } else if (std::abs(maxima - 3.0) < kCountTolerance) {
    c.motion = Motion::kZigzag2;
  } else {
    std::snprintf(why, sizeof why, "a closed loop with %.2f psi maxima a period", maxima);
    c.reason = why;
  }
}

}  // namespace

// Under gravity, (0, -g), the frame is the paper's (x, y) itself, and the
// components are the drift's own bits.
double driftAngle(double driftX, double driftY, const model::ForceTerms& terms) {
  Eigen::Vector2d up(0.0, 1.0);  // no force on v: the field's axis, or the paper's x
  if (terms.onVelocity) {
    up = -Eigen::Vector2d(terms.force[0], terms.force[1]).normalized();
  } else if (terms.onDeformation) {
    // The tensor's axis, at half the angle of (Q11, Q12), is the frame's x.
    const double axis = 0.5 * std::atan2(terms.tensor[1], terms.tensor[0]);
    up = Eigen::Vector2d(-std::sin(axis), std::cos(axis));
  }
  const Eigen::Vector2d across(up.y(), -up.x());
  const double along = driftX * up.x() + driftY * up.y();
  const double sideways = driftX * across.x() + driftY * across.y();
  return std::atan2(along, std::abs(sideways));
}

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
  return classifyTrajectory(samples, parameters, model::forceTerms(parameters));
}

Classification classifyTrajectory(const std::vector<TrajectorySample>& samples,
                                  const model::Parameters& parameters,
                                  const model::ForceTerms& forces) {
  Classification c;
  if (const auto circle = freeCircularMotion(parameters)) c.omega0 = circle->omega0;
  if (samples.size() < 10) {
    c.reason = "too few samples";
    return c;
  }
  const Series series = toSeries(samples);
  const Orbit o = measure(series);
  c.vMean = o.vMean;
  c.sMean = o.sMean;

  // 1. Still.
  if (o.v.hi < kStillSpeed) {
    c.motion = Motion::kMotionless;
    c.settled = true;
    return c;
  }
  // 2. A fixed direction and axis: straight, or on the way to a fixed point.
  if (o.phiStill() && o.psiStill()) return fixedDirection(series, o, c);
  // 3. Uniform rotation: free circular motion.
  if (const auto rate = uniformRotation(series, o)) {
    c.motion = Motion::kCircular;
    c.periodic = true;
    c.settled = true;
    c.omega = std::abs(*rate);
    c.period = kTwoPi / *c.omega;
    return c;
  }

  // psi, v and s fixed while phi turns at a changing rate: a rotation still
  // slowing down or speeding up (the uniform one was caught above).
  if (o.psiStill() && o.vStill() && o.sStill()) {
    c.reason = "phi turns at a changing rate while psi, v and s stay fixed";
    return c;
  }

  // 4. An oscillation: returns to the Poincare section.
  const bool winding = winds(series, o);
  const std::vector<double> section = poincareSection(series, o, winding);
  const Quarters amplitude = quarterAmplitudes(series, o, !winding);
  const Trend trend = trendOf(amplitude);
  char why[200];
  auto decayingVerdict = [&] {
    // A loop (phi within less than a turn) contracting in every variable,
    // its amplitude heading to 0, approaches the fixed point it swings
    // around: straight. Anything else still changing is unclassified.
    if (trend == Trend::kDecaying && !winding && o.phi.size() < kTwoPi &&
        everyAmplitudeFalls(series, o) && headsToZero(amplitude, series.quarterDuration())) {
      // The fixed point: the centre the last quarter swings around.
      setStraight(c, meanOf(series.phi, series.at(3), series.at(4)),
                  meanOf(series.psi, series.at(3), series.at(4)), o);
      std::snprintf(why, sizeof why,
                    "an oscillation still decaying towards a straight motion: amplitude %.3g, "
                    "%.3g, %.3g, %.3g in the window's quarters",
                    amplitude[0], amplitude[1], amplitude[2], amplitude[3]);
    } else {
      std::snprintf(why, sizeof why,
                    "the orbit still %s: amplitude %.6g, %.6g, %.6g, %.6g in the window's quarters",
                    trend == Trend::kGrowing ? "grows" : "changes size", amplitude[0], amplitude[1],
                    amplitude[2], amplitude[3]);
    }
    c.reason = why;
    return c;
  };
  if (section.size() < 4) {
    if (trend != Trend::kSteady) return decayingVerdict();
    c.reason = "fewer than four returns to the Poincare section in the window";
    return c;
  }
  const ReturnMetric distance(series, o);
  const Returns returns = returnMap(section, distance);
  // The quarters' amplitudes say something only when a quarter holds a whole
  // period (or, without one, a whole return).
  const double quarter = series.quarterDuration();
  const double longest = returns.k ? (section[*returns.k] - section[0]) * series.dt
                                   : (section.back() - section.front()) * series.dt /
                                         static_cast<double>(section.size() - 1);
  if (trend != Trend::kSteady && longest <= quarter) return decayingVerdict();
  if (!returns.k) {
    if (returns.converging) {
      c.reason = "still converging onto a closed orbit";
    } else {
      c.reason = "the orbit does not repeat (quasi-periodic or chaotic)";
      c.settled = true;  // its size is steady: longer runs are unlikely to help
    }
    return c;
  }
  if (returns.drifting) {
    c.reason = "successive periods agree but the orbit still drifts across the window";
    return c;
  }
  // Whole periods only, from the first return to the last one a whole number
  // of periods later.
  const std::size_t k = *returns.k;
  const std::size_t periods = (section.size() - 1) / k;
  const double from = section.front(), to = section[periods * k];
  c.periodic = true;
  c.settled = true;
  c.period = (to - from) * series.dt / static_cast<double>(periods);
  c.omega = kTwoPi / *c.period;
  // 5. Its type.
  nameOrbit(c, series, o, winding, from, to, periods, k, parameters, forces);
  return c;
}

}  // namespace spp::analysis
