#include "analysis/equilibrium_continuation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "analysis/arclength.h"
#include "analysis/continuation_flows.h"
#include "util/stop.h"

namespace spp::analysis {
namespace {

// Newton's corrections: few are needed near a regular branch; a step that
// needs more than this is too long.
constexpr int kNewtonIterations = 8;
// A real part this close to 0, with an imaginary part, is a Hopf point's
// pair; a sign change of the test function without one is a neutral saddle.
constexpr double kOnImaginaryAxis = 1e-6;
constexpr double kNonzeroFrequency = 1e-8;

// F(u; p) and its derivatives, with the parameter as the last unknown.
template <class Flow>
class Equations {
 public:
  static constexpr int kD = Flow::kDim;
  static constexpr int kN = kD + 1;
  using X = arclength::Vector<kN>;
  using A = arclength::Jacobian<kN>;
  using U = typename Flow::U;

  Equations(const model::Parameters& base, const model::ParameterInfo& parameter)
      : base_(base), parameter_(parameter) {}

  Flow at(double value) const {
    model::Parameters p = base_;
    parameter_.of(p) = value;
    return Flow(p);
  }
  U value(const X& x) const { return at(x[kD]).derivative(x.template head<kD>()); }
  // The system as arclength.h takes it.
  std::optional<arclength::Linearisation<kN>> operator()(const X& x) const {
    return arclength::Linearisation<kN>{.residual = value(x), .jacobian = jacobian(x)};
  }
  // [J | dF/dp].
  A jacobian(const X& x) const {
    A m;
    m.template leftCols<kD>() = at(x[kD]).jacobian(x.template head<kD>());
    const double h = flows::parameterStep<Flow>(x[kD]);
    X up = x, down = x;
    up[kD] += h;
    down[kD] -= h;
    m.col(kD) = (value(up) - value(down)) / (2.0 * h);
    return m;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& parameter_;
};

// The equilibrium at a fixed parameter value, from a guess.
template <class Flow, class X>
std::optional<X> atValue(const Equations<Flow>& f, X guess, double value, double tolerance) {
  constexpr int kN = Equations<Flow>::kN;
  X along = X::Zero();
  along[kN - 1] = 1.0;
  guess[kN - 1] = value;
  return arclength::correct<kN>(f, guess, along, guess, tolerance, kNewtonIterations);
}

template <class Flow>
Eigen::VectorXcd eigenvaluesAt(const Equations<Flow>& f, const typename Equations<Flow>::X& x) {
  constexpr int kD = Flow::kDim;
  using J = typename Flow::J;
  return Eigen::EigenSolver<J>(f.at(x[kD]).jacobian(x.template head<kD>()), false).eigenvalues();
}

template <class Flow>
EquilibriumPoint pointAt(const Equations<Flow>& f, const typename Equations<Flow>::X& x) {
  constexpr int kD = Flow::kDim;
  EquilibriumPoint p;
  p.param = x[kD];
  p.state = x.template head<kD>();
  p.eigenvalues = eigenvaluesAt(f, x);
  p.stable = p.eigenvalues.real().maxCoeff() < 0.0;
  const Flow flow = f.at(x[kD]);
  p.speed = flow.speed(x.template head<kD>());
  p.deformation = flow.deformation(x.template head<kD>());
  return p;
}

// The bialternate product's determinant, prod over i < j of (mu_i + mu_j):
// real, and 0 where a pair sums to 0, as a complex pair does on the
// imaginary axis (in two dimensions, the trace).
double hopfTest(const Eigen::VectorXcd& mu) {
  std::complex<double> product = 1.0;
  for (int i = 0; i < mu.size(); ++i) {
    for (int j = i + 1; j < mu.size(); ++j) product *= mu[i] + mu[j];
  }
  return product.real();
}

bool hasImaginaryPair(const Eigen::VectorXcd& mu) {
  for (int i = 0; i < mu.size(); ++i) {
    if (std::abs(mu[i].imag()) > kNonzeroFrequency && std::abs(mu[i].real()) < kOnImaginaryAxis)
      return true;
  }
  return false;
}

// The three test functions at a point of the branch with its tangent.
struct Tests {
  double fold, branch, hopf;
};
template <class Flow, class X>
Tests testsAt(const Equations<Flow>& f, const X& x, const X& t) {
  constexpr int kN = Equations<Flow>::kN;
  return {.fold = t[kN - 1],
          .branch = arclength::bordered<kN>(f.jacobian(x), t).determinant(),
          .hopf = hopfTest(eigenvaluesAt(f, x))};
}

double pick(const Tests& t, SpecialType type) {
  switch (type) {
    case SpecialType::kFold:
      return t.fold;
    case SpecialType::kBranchPoint:
      return t.branch;
    case SpecialType::kHopf:
      return t.hopf;
  }
  return 0.0;
}

// Where the test function of `type` is 0 between x0 (tangent t0) and the
// point `step` along the arclength.
template <class Flow, class X>
std::optional<X> locate(const Equations<Flow>& f, const X& x0, const X& t0, double step,
                        SpecialType type, double tolerance) {
  return arclength::locate<Equations<Flow>::kN>(
      f, x0, t0, step, [&](const X& x, const X& t) { return pick(testsAt(f, x, t), type); },
      tolerance, kNewtonIterations);
}

std::string describeValue(const model::ParameterInfo& parameter, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s = %.10g", std::string(parameter.key).c_str(), value);
  return text;
}

}  // namespace

std::string_view toString(SpecialType t) {
  switch (t) {
    case SpecialType::kHopf:
      return "hopf";
    case SpecialType::kFold:
      return "fold";
    case SpecialType::kBranchPoint:
      return "branch-point";
  }
  return "?";
}

namespace {

template <class Flow>
EquilibriumBranch continueBranch(const model::Parameters& base,
                                 const model::ParameterInfo& parameter,
                                 const typename Flow::U& start,
                                 const ContinuationSettings& settings) {
  constexpr int kD = Flow::kDim, kN = kD + 1;
  using X = arclength::Vector<kN>;
  using A = arclength::Jacobian<kN>;
  const Equations<Flow> f(base, parameter);
  const double from = parameter.of(base);
  X guess;
  guess << start, from;
  const std::optional<X> first = atValue(f, guess, from, settings.tolerance);
  if (!first) throw std::invalid_argument("no equilibrium near the start state");
  // Along increasing p towards `to`, or decreasing.
  X direction = X::Zero();
  direction[kD] = settings.to >= from ? 1.0 : -1.0;
  const A a0 = f.jacobian(*first);
  if (std::abs(arclength::bordered<kN>(a0, direction).determinant()) < 1e-12 &&
      std::abs(a0.template leftCols<kD>().determinant()) < 1e-12) {
    throw std::invalid_argument(
        "the equilibrium is not isolated (without a force the straight motion turns with v)");
  }

  EquilibriumBranch branch;
  X x = *first, t = arclength::tangent<kN>(a0, direction);
  branch.points.push_back(pointAt(f, x));
  Tests tests = testsAt(f, x, t);
  double step = settings.step;
  const double span = std::abs(settings.to - from);
  while (static_cast<int>(branch.points.size()) < settings.maxPoints) {
    util::throwIfStopped();
    const X predicted = x + step * t;
    int iterations = 0;
    const std::optional<X> next = arclength::correct<kN>(
        f, predicted, t, predicted, settings.tolerance, kNewtonIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        branch.stop = "no convergence beyond " + describeValue(parameter, x[kD]);
        return branch;
      }
      continue;
    }
    const X tNext = arclength::tangent<kN>(f.jacobian(*next), t);
    const Tests testsNext = testsAt(f, *next, tNext);
    // Special points between x and next, in the order they lie.
    for (const SpecialType type :
         {SpecialType::kFold, SpecialType::kBranchPoint, SpecialType::kHopf}) {
      // With the tangent oriented continuously, det[J | F_p; t] keeps its
      // sign through a fold and changes it where another branch crosses.
      if ((pick(tests, type) < 0.0) == (pick(testsNext, type) < 0.0)) continue;
      const std::optional<X> found = locate(f, x, t, step, type, settings.tolerance);
      if (!found) continue;
      SpecialPoint s{.type = type, .at = pointAt(f, *found), .after = branch.points.size() - 1};
      if (type == SpecialType::kHopf && !hasImaginaryPair(s.at.eigenvalues)) continue;
      branch.special.push_back(s);
      if (toString(type) == settings.stopAt) {
        branch.points.push_back(s.at);
        branch.stop = "stopped at the first " + std::string(settings.stopAt) + " point";
        return branch;
      }
    }
    const bool passed = (x[kD] - settings.to) * ((*next)[kD] - settings.to) <= 0.0;
    if (passed) {
      // On the chord; failing that, from the later point.
      auto end = atValue(f, arclength::chordAt<kN>(x, *next, kD, settings.to), settings.to,
                         settings.tolerance);
      if (!end) end = atValue(f, *next, settings.to, settings.tolerance);
      if (end) {
        branch.points.push_back(pointAt(f, *end));
      }
      branch.stop = "reached " + describeValue(parameter, settings.to);
      return branch;
    }
    if (!parameter.range.contains((*next)[kD]) || !next->allFinite() ||
        Flow::runaway(next->template head<kD>())) {
      branch.stop = "left the range of " + std::string(parameter.key) + " at " +
                    describeValue(parameter, (*next)[kD]);
      return branch;
    }
    x = *next;
    t = tNext;
    tests = testsNext;
    branch.points.push_back(pointAt(f, x));
    step = std::min({iterations <= 3   ? 1.3 * step
                     : iterations >= 6 ? 0.7 * step
                                       : step,
                     settings.maxStep, std::max(span, settings.minStep)});
  }
  branch.stop = "stopped after " + std::to_string(settings.maxPoints) + " points";
  return branch;
}

template <class Flow>
EquilibriumBranch switchAtBranchPoint(const model::Parameters& base,
                                      const model::ParameterInfo& parameter,
                                      const typename Flow::U& state, double value,
                                      const ContinuationSettings& settings) {
  constexpr int kD = Flow::kDim, kN = kD + 1;
  using X = arclength::Vector<kN>;
  using A = arclength::Jacobian<kN>;
  const Equations<Flow> f(base, parameter);
  X point;
  point << state, value;
  const Eigen::JacobiSVD<A> svd(f.jacobian(point), Eigen::ComputeFullV);
  // The last singular value is 0 at a branch point (rank kD - 1): relative
  // to the largest, it is what the file's 12 digits leave of it.
  const Eigen::Matrix<double, kD, 1> sigma = svd.singularValues();
  if (sigma[kD - 1] > 1e-6 * sigma[0]) {
    throw std::invalid_argument("[J | dF/dp] has rank " + std::to_string(kD) +
                                " there: not a branch point");
  }
  const Eigen::Matrix<double, kN, 2> null = svd.matrixV().template rightCols<2>();
  // The followed branch: the equilibria nearest the point just either side.
  constexpr double kDelta = 1e-4;
  const auto below = atValue(f, point, value - kDelta, settings.tolerance);
  const auto above = atValue(f, point, value + kDelta, settings.tolerance);
  if (!below || !above) throw std::invalid_argument("no branch passes through the point");
  const Eigen::Vector2d old = null.transpose() * (*above - *below);
  X direction = null * Eigen::Vector2d(-old[1], old[0]).normalized();
  if (direction[kD] * (settings.to - value) < 0.0) direction = -direction;
  const X predicted = point + kBranchOffset * direction;
  const auto first = arclength::correct<kN>(f, predicted, direction, predicted, settings.tolerance,
                                            kNewtonIterations);
  if (!first) throw std::invalid_argument("Newton's method finds no other branch there");
  model::Parameters at = base;
  parameter.of(at) = (*first)[kD];
  return continueBranch<Flow>(at, parameter, first->template head<kD>(), settings);
}

}  // namespace

EquilibriumBranch continueEquilibrium(const model::Parameters& base,
                                      const model::ParameterInfo& parameter,
                                      const model::FullModel::Core& start,
                                      const ContinuationSettings& settings) {
  return continueBranch<flows::Full>(base, parameter, start, settings);
}

EquilibriumBranch continueReducedEquilibrium(const model::Parameters& base,
                                             const model::ParameterInfo& parameter,
                                             const Eigen::Vector2d& start,
                                             const ContinuationSettings& settings) {
  return continueBranch<flows::Reduced>(base, parameter, start, settings);
}

EquilibriumBranch continueFromBranchPoint(const model::Parameters& base,
                                          const model::ParameterInfo& parameter,
                                          const model::FullModel::Core& state, double value,
                                          const ContinuationSettings& settings) {
  return switchAtBranchPoint<flows::Full>(base, parameter, state, value, settings);
}

EquilibriumBranch continueReducedFromBranchPoint(const model::Parameters& base,
                                                 const model::ParameterInfo& parameter,
                                                 const Eigen::Vector2d& state, double value,
                                                 const ContinuationSettings& settings) {
  return switchAtBranchPoint<flows::Reduced>(base, parameter, state, value, settings);
}

}  // namespace spp::analysis
