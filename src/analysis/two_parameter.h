#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/arclength.h"
#include "analysis/equilibrium_continuation.h"
#include "model/full_model.h"
#include "model/parameter_info.h"
#include "util/number_text.h"
#include "util/stop.h"

// What the lines of special points in two parameters share (the Hopf line,
// folds, folds of cycles, period doublings, tori, branch points of cycles): the unknowns end with
// (p, q), the equations with one test function g = 0 that holds on the line
// only, its row of the Jacobian by central differences (it sets how
// Newton's method converges; the residual, not it, sets where the line is),
// and the curve followed by pseudo-arclength until q reaches settings.to.
namespace spp::analysis {

// A line of special points other than Hopf points: "fold", "fold-of-cycles",
// "period-doubling", "torus", "branch-point"; for an orbit, the period and a
// point on it.
struct SpecialLinePoint {
  double param = 0.0, param2 = 0.0;
  model::FullModel::Core state = model::FullModel::Core::Zero();
  double period = NAN;
};
struct SpecialLine {
  std::string name;
  std::vector<SpecialLinePoint> points;
  std::string stop;
};

}  // namespace spp::analysis

namespace spp::analysis::two_parameter {

// Row k of the Jacobian of a scalar g at x, by central differences with
// steps 1e-6 (1 + |x_i|).
template <int N, class G>
Eigen::Matrix<double, 1, N> gradient(const G& g, const arclength::Vector<N>& x) {
  Eigen::Matrix<double, 1, N> row;
  for (int i = 0; i < N; ++i) {
    const double h = 1e-6 * (1.0 + std::abs(x[i]));
    arclength::Vector<N> plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    row[i] = (g(plus) - g(minus)) / (2.0 * h);
  }
  return row;
}

inline std::string describe(const model::ParameterInfo& q, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s = %.10g", std::string(q.key).c_str(), value);
  return text;
}

// A line taken this many points in a row at steps under kStallFraction of
// its largest step ends.
inline constexpr double kStallFraction = 0.01;
inline constexpr int kStalledPoints = 20;

template <int N>
struct Line {
  std::vector<arclength::Vector<N>> points;
  std::string stop;
  bool converged = true;  // false where it stopped for want of convergence
};

// The curve through `start` (corrected first at its q), X = (..., p, q).
// `accept(x)` is told every point taken (an orbit's phase condition moves
// with it). Throws std::invalid_argument where the start is not on a line.
template <int N, class System, class Accept>
Line<N> follow(const System& system, arclength::Vector<N> x, const model::ParameterInfo& p,
               const model::ParameterInfo& q, const ContinuationSettings& settings,
               int maxIterations, const Accept& accept) {
  using X = arclength::Vector<N>;
  X fixed = X::Zero();
  fixed[N - 1] = 1.0;
  const auto first = arclength::correct<N>(system, x, fixed, x, settings.tolerance, maxIterations);
  if (!first) throw std::invalid_argument("Newton's method finds no special point near the start");
  x = *first;
  accept(x);
  X direction = X::Zero();
  direction[N - 1] = settings.to >= x[N - 1] ? 1.0 : -1.0;
  auto l = system(x);
  if (!l) throw std::invalid_argument("the test function cannot be evaluated at the start");
  X t = arclength::tangent<N>(l->jacobian, direction);
  Line<N> line;
  line.points.push_back(x);
  double step = settings.step;
  int stalled = 0;  // points in a row taken at steps below kStallFraction of the largest
  while (static_cast<int>(line.points.size()) < settings.maxPoints) {
    util::throwIfStopped();
    const X predicted = x + step * t;
    int iterations = 0;
    const auto next = arclength::correct<N>(system, predicted, t, predicted, settings.tolerance,
                                            maxIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        line.stop = "no convergence beyond " + describe(q, x[N - 1]);
        line.converged = false;
        return line;
      }
      continue;
    }
    if ((x[N - 1] - settings.to) * ((*next)[N - 1] - settings.to) <= 0.0) {
      // On the chord (the period-doubling line ended past gamma = 4.1 from
      // the later point with q alone moved: its multiplier moves by 6 per
      // 1e-3 of h).
      const X through = arclength::chordAt<N>(x, *next, N - 1, settings.to);
      // Where the point at q = to does not converge even so, the converged
      // point just beyond it ends the line, so that it spans its range, where
      // both numbers are valid.
      const auto end =
          arclength::correct<N>(system, through, fixed, through, settings.tolerance, maxIterations);
      if (end) {
        line.points.push_back(*end);
      } else if (p.range.contains((*next)[N - 2]) && q.range.contains((*next)[N - 1])) {
        line.points.push_back(*next);
      }
      line.stop = "reached " + describe(q, settings.to);
      return line;
    }
    l = system(*next);
    if (!l) {
      step *= 0.5;
      continue;
    }
    t = arclength::tangent<N>(l->jacobian, t);
    x = *next;
    accept(x);
    line.points.push_back(x);
    // Where a line runs into a point its test function does not resolve (the
    // zigzag-1 torus line near gamma = 1.34, g = 0.285 at kappa = 0.2),
    // Newton's method converges slowly at steps that never grow again, each
    // point a second's work: stop there and say so.
    stalled = step < kStallFraction * settings.maxStep ? stalled + 1 : 0;
    if (stalled == kStalledPoints) {
      line.stop = "no progress beyond " + describe(q, x[N - 1]) + " (its steps fell below " +
                  util::roughNumberText(kStallFraction * settings.maxStep) + ")";
      line.converged = false;
      return line;
    }
    if (!p.range.contains(x[N - 2]) || !q.range.contains(x[N - 1])) {
      line.stop = "left the range of " + std::string(p.key) + " or " + std::string(q.key);
      return line;
    }
    step = std::min({iterations <= 3   ? 1.3 * step
                     : iterations >= 6 ? 0.7 * step
                                       : step,
                     settings.maxStep});
  }
  line.stop = "stopped after " + std::to_string(settings.maxPoints) + " points, at " +
              describe(q, x[N - 1]);
  return line;
}

}  // namespace spp::analysis::two_parameter
