#include "analysis/equilibrium_continuation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "analysis/arclength.h"
#include "analysis/stability.h"

namespace spp::analysis {
namespace {

using model::FullModel;
using Core = FullModel::Core;
using Vector5d = Eigen::Matrix<double, 5, 1>;
using Matrix45d = Eigen::Matrix<double, 4, 5>;

// Newton's corrections: few are needed near a regular branch; a step that
// needs more than this is too long.
constexpr int kNewtonIterations = 8;
// A real part this close to 0, with an imaginary part, is a Hopf point's
// pair; a sign change of the test function without one is a neutral saddle.
constexpr double kOnImaginaryAxis = 1e-6;
constexpr double kNonzeroFrequency = 1e-8;

// F(v, S; p) and its derivatives, with the parameter as the fifth unknown.
class Equations {
 public:
  Equations(const model::Parameters& base, const model::ParameterInfo& parameter)
      : base_(base), parameter_(parameter) {}

  FullModel at(double value) const {
    model::Parameters p = base_;
    parameter_.of(p) = value;
    return FullModel(p);
  }
  Core value(const Vector5d& x) const { return at(x[4]).coreDerivative(x.head<4>()); }
  // [J | dF/dp]. Every number of the model enters eqs (1.1)-(1.2) linearly,
  // so the central difference is exact but for rounding, at any step.
  // The system as arclength.h takes it.
  std::optional<arclength::Linearisation<5>> operator()(const Vector5d& x) const {
    return arclength::Linearisation<5>{.residual = value(x), .jacobian = jacobian(x)};
  }
  Matrix45d jacobian(const Vector5d& x) const {
    Matrix45d m;
    m.leftCols<4>() = at(x[4]).jacobian(x.head<4>());
    const double h = 0.5 * (1.0 + std::abs(x[4]));
    Vector5d up = x, down = x;
    up[4] += h;
    down[4] -= h;
    m.col(4) = (value(up) - value(down)) / (2.0 * h);
    return m;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& parameter_;
};

// The equilibrium at a fixed parameter value, from a guess.
std::optional<Vector5d> atValue(const Equations& f, Vector5d guess, double value,
                                double tolerance) {
  Vector5d along = Vector5d::Zero();
  along[4] = 1.0;
  guess[4] = value;
  return arclength::correct<5>(f, guess, along, guess, tolerance, kNewtonIterations);
}

EquilibriumPoint pointAt(const Equations& f, const Vector5d& x) {
  EquilibriumPoint p;
  p.param = x[4];
  p.state = x.head<4>();
  const FullModel model = f.at(x[4]);
  p.eigenvalues = eigenvalues(model, p.state);
  p.stable = p.eigenvalues.real().maxCoeff() < 0.0;
  return p;
}

// The bialternate product's determinant, prod over i < j of (mu_i + mu_j):
// real, and 0 where a pair sums to 0, as a complex pair does on the
// imaginary axis.
double hopfTest(const Eigen::Vector4cd& mu) {
  std::complex<double> product = 1.0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) product *= mu[i] + mu[j];
  }
  return product.real();
}

bool hasImaginaryPair(const Eigen::Vector4cd& mu) {
  for (int i = 0; i < 4; ++i) {
    if (std::abs(mu[i].imag()) > kNonzeroFrequency && std::abs(mu[i].real()) < kOnImaginaryAxis)
      return true;
  }
  return false;
}

// The three test functions at a point of the branch with its tangent.
struct Tests {
  double fold, branch, hopf;
};
Tests testsAt(const Equations& f, const Vector5d& x, const Vector5d& t) {
  const Matrix45d a = f.jacobian(x);
  return {.fold = t[4],
          .branch = arclength::bordered<5>(a, t).determinant(),
          .hopf = hopfTest(eigenvalues(f.at(x[4]), x.head<4>()))};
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
std::optional<Vector5d> locate(const Equations& f, const Vector5d& x0, const Vector5d& t0,
                               double step, SpecialType type, double tolerance) {
  return arclength::locate<5>(
      f, x0, t0, step, [&](const Vector5d& x, const Vector5d& t) { return pick(testsAt(f, x, t), type); },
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

EquilibriumBranch continueEquilibrium(const model::Parameters& base,
                                      const model::ParameterInfo& parameter,
                                      const Core& start, const ContinuationSettings& settings) {
  const Equations f(base, parameter);
  const double from = parameter.of(base);
  Vector5d guess;
  guess << start, from;
  const std::optional<Vector5d> first = atValue(f, guess, from, settings.tolerance);
  if (!first) throw std::invalid_argument("no equilibrium near the start state");
  // Along increasing p towards `to`, or decreasing.
  Vector5d direction = Vector5d::Zero();
  direction[4] = settings.to >= from ? 1.0 : -1.0;
  const Matrix45d a0 = f.jacobian(*first);
  if (std::abs(arclength::bordered<5>(a0, direction).determinant()) < 1e-12 &&
      std::abs(a0.leftCols<4>().determinant()) < 1e-12) {
    throw std::invalid_argument(
        "the equilibrium is not isolated (without a force the straight motion turns with v)");
  }

  EquilibriumBranch branch;
  Vector5d x = *first, t = arclength::tangent<5>(a0, direction);
  branch.points.push_back(pointAt(f, x));
  Tests tests = testsAt(f, x, t);
  double step = settings.step;
  const double span = std::abs(settings.to - from);
  while (static_cast<int>(branch.points.size()) < settings.maxPoints) {
    const Vector5d predicted = x + step * t;
    int iterations = 0;
    const std::optional<Vector5d> next = arclength::correct<5>(
        f, predicted, t, predicted, settings.tolerance, kNewtonIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        branch.stop = "no convergence beyond " + describeValue(parameter, x[4]);
        return branch;
      }
      continue;
    }
    const Vector5d tNext = arclength::tangent<5>(f.jacobian(*next), t);
    const Tests testsNext = testsAt(f, *next, tNext);
    // Special points between x and next, in the order they lie.
    for (const SpecialType type : {SpecialType::kFold, SpecialType::kBranchPoint,
                                   SpecialType::kHopf}) {
      // With the tangent oriented continuously, det[J | F_p; t] keeps its
      // sign through a fold and changes it where another branch crosses.
      if ((pick(tests, type) < 0.0) == (pick(testsNext, type) < 0.0)) continue;
      const std::optional<Vector5d> found = locate(f, x, t, step, type, settings.tolerance);
      if (!found) continue;
      SpecialPoint s{.type = type, .at = pointAt(f, *found), .after = branch.points.size() - 1};
      if (type == SpecialType::kHopf && !hasImaginaryPair(s.at.eigenvalues)) continue;
      branch.special.push_back(s);
    }
    const bool passed = (x[4] - settings.to) * ((*next)[4] - settings.to) <= 0.0;
    if (passed) {
      if (const auto end = atValue(f, *next, settings.to, settings.tolerance)) {
        branch.points.push_back(pointAt(f, *end));
      }
      branch.stop = "reached " + describeValue(parameter, settings.to);
      return branch;
    }
    if (!parameter.range.contains((*next)[4]) || !next->allFinite() ||
        next->head<4>().norm() > FullModel::kRunaway) {
      branch.stop = "left the range of " + std::string(parameter.key) + " at " +
                    describeValue(parameter, (*next)[4]);
      return branch;
    }
    x = *next;
    t = tNext;
    tests = testsNext;
    branch.points.push_back(pointAt(f, x));
    step = std::min({iterations <= 3 ? 1.3 * step : iterations >= 6 ? 0.7 * step : step,
                     settings.maxStep, std::max(span, settings.minStep)});
  }
  branch.stop = "stopped after " + std::to_string(settings.maxPoints) + " points";
  return branch;
}

EquilibriumBranch continueFromBranchPoint(const model::Parameters& base,
                                          const model::ParameterInfo& parameter,
                                          const Core& state, double value,
                                          const ContinuationSettings& settings) {
  const Equations f(base, parameter);
  Vector5d point;
  point << state, value;
  const Eigen::JacobiSVD<Matrix45d> svd(f.jacobian(point), Eigen::ComputeFullV);
  // The fourth singular value is 0 at a branch point (rank 3): relative to
  // the largest, it is what the file's 12 digits leave of it.
  const Eigen::Vector4d sigma = svd.singularValues();
  if (sigma[3] > 1e-6 * sigma[0])
    throw std::invalid_argument("[J | dF/dp] has rank 4 there: not a branch point");
  const Eigen::Matrix<double, 5, 2> null = svd.matrixV().rightCols<2>();
  // The followed branch: the equilibria nearest the point just either side.
  constexpr double kDelta = 1e-4;
  const auto below = atValue(f, point, value - kDelta, settings.tolerance);
  const auto above = atValue(f, point, value + kDelta, settings.tolerance);
  if (!below || !above) throw std::invalid_argument("no branch passes through the point");
  const Eigen::Vector2d old = null.transpose() * (*above - *below);
  Vector5d direction = null * Eigen::Vector2d(-old[1], old[0]).normalized();
  if (direction[4] * (settings.to - value) < 0.0) direction = -direction;
  const Vector5d predicted = point + kBranchOffset * direction;
  const auto first = arclength::correct<5>(f, predicted, direction, predicted,
                                           settings.tolerance, kNewtonIterations);
  if (!first) throw std::invalid_argument("Newton's method finds no other branch there");
  model::Parameters at = base;
  parameter.of(at) = (*first)[4];
  return continueEquilibrium(at, parameter, first->head<4>(), settings);
}

}  // namespace spp::analysis
