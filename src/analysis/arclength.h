#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <optional>

// The steps that pseudo-arclength continuation takes on any branch: X in R^N
// (the state and, last, the parameter), equations F(X) = 0 in R^(N-1). A
// system gives, at X, its residual and Jacobian (or nothing where it cannot
// be evaluated: a blown-up orbit).
namespace spp::analysis::arclength {

template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Jacobian = Eigen::Matrix<double, N - 1, N>;

template <int N>
struct Linearisation {
  Vector<N - 1> residual;
  Jacobian<N> jacobian;
};

template <int N>
Eigen::Matrix<double, N, N> bordered(const Jacobian<N>& a, const Vector<N>& t) {
  Eigen::Matrix<double, N, N> m;
  m.template topRows<N - 1>() = a;
  m.row(N - 1) = t.transpose();
  return m;
}

// The unit null vector of the Jacobian, oriented along `previous`.
template <int N>
Vector<N> tangent(const Jacobian<N>& a, const Vector<N>& previous) {
  Vector<N> rhs = Vector<N>::Zero();
  rhs[N - 1] = 1.0;
  const Vector<N> t = bordered<N>(a, previous).fullPivLu().solve(rhs);
  return (t.dot(previous) < 0.0 ? -t : t).normalized();
}

// Newton's method on F = 0 within the hyperplane through `predicted` normal
// to `t`. `system(X)` returns an std::optional<Linearisation<N>>.
template <int N, class System>
std::optional<Vector<N>> correct(const System& system, Vector<N> x, const Vector<N>& t,
                                 const Vector<N>& predicted, double tolerance, int maxIterations,
                                 int* iterations = nullptr) {
  for (int k = 1; k <= maxIterations; ++k) {
    const auto l = system(x);
    if (!l) return std::nullopt;
    Vector<N> residual;
    residual.template head<N - 1>() = l->residual;
    residual[N - 1] = t.dot(x - predicted);
    const Vector<N> dx = bordered<N>(l->jacobian, t).fullPivLu().solve(-residual);
    if (!dx.allFinite()) return std::nullopt;
    x += dx;
    if (dx.norm() < tolerance * (1.0 + x.norm())) {
      const auto at = system(x);
      if (!at || at->residual.norm() > 1e3 * tolerance) continue;
      if (iterations) *iterations = k;
      return x;
    }
  }
  return std::nullopt;
}

// The point on the chord from x to y (two points of a branch either side of
// `value` in component k) where that component is `value`: the guess for a
// branch's end at `value`. Better than y with component k alone moved,
// which lies off the branch by its slope times the overshoot (a doubled
// orbit's period moves by some -450 per unit of h). Where x and y have the
// same component k (both at `value`), y.
template <int N>
Vector<N> chordAt(const Vector<N>& x, const Vector<N>& y, int k, double value) {
  const double along = (value - x[k]) / (y[k] - x[k]);
  Vector<N> at = x + (std::isfinite(along) ? along : 1.0) * (y - x);
  at[k] = value;
  return at;
}

// Where `test` (a function of a corrected point and its tangent) changes
// sign between x0 (tangent t0) and the point `step` along the arclength:
// bisection on the arclength, each trial corrected onto the branch.
template <int N, class System, class Test>
std::optional<Vector<N>> locate(const System& system, const Vector<N>& x0, const Vector<N>& t0,
                                double step, const Test& test, double tolerance,
                                int maxIterations) {
  const auto l0 = system(x0);
  if (!l0) return std::nullopt;
  const bool negative0 = test(x0, t0) < 0.0;
  double lo = 0.0, hi = step;
  std::optional<Vector<N>> best;
  for (int k = 0; k < 60 && hi - lo > 1e-15 * step; ++k) {
    const double mid = 0.5 * (lo + hi);
    const Vector<N> predicted = x0 + mid * t0;
    const auto x = correct<N>(system, predicted, t0, predicted, tolerance, maxIterations);
    if (!x) return best;
    const auto l = system(*x);
    if (!l) return best;
    best = *x;
    if ((test(*x, tangent<N>(l->jacobian, t0)) < 0.0) == negative0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return best;
}

}  // namespace spp::analysis::arclength
