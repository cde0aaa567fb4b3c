#include "analysis/hopf_curve.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/arclength.h"
#include "analysis/two_parameter.h"

namespace spp::analysis {
namespace {

using model::FullModel;
constexpr int kN = 6;  // (u, p, q)
using X = arclength::Vector<kN>;
constexpr int kNewtonIterations = 12;

// The eigenvalue with Im > 0 nearest the imaginary axis; NaN where none is complex.
std::complex<double> criticalPair(const Eigen::Matrix4d& j) {
  const Eigen::Vector4cd mu = Eigen::EigenSolver<Eigen::Matrix4d>(j).eigenvalues();
  std::complex<double> best(NAN, NAN);
  for (int i = 0; i < 4; ++i) {
    if (mu[i].imag() > 1e-9 && !(std::abs(mu[i].real()) >= std::abs(best.real()))) best = mu[i];
  }
  return best;
}

// F = 0 and one test function of J: Re mu of the critical pair (a Hopf
// point) or det J (a fold: a real eigenvalue at 0).
enum class Test { kHopf, kFold };

class LineSystem {
 public:
  LineSystem(const model::Parameters& base, const model::ParameterInfo& p,
             const model::ParameterInfo& q, Test test)
      : base_(base), p_(p), q_(q), test_(test) {}

  FullModel at(const X& x) const {
    model::Parameters m = base_;
    p_.of(m) = x[4];
    q_.of(m) = x[5];
    return FullModel(m);
  }
  double test(const X& x) const {
    const Eigen::Matrix4d j = at(x).jacobian(x.head<4>());
    return test_ == Test::kHopf ? criticalPair(j).real() : j.determinant();
  }

  std::optional<arclength::Linearisation<kN>> operator()(const X& x) const {
    arclength::Linearisation<kN> l;
    const FullModel m = at(x);
    l.residual.head<4>() = m.coreDerivative(x.head<4>());
    l.residual[4] = test(x);
    if (!l.residual.allFinite()) return std::nullopt;
    l.jacobian.setZero();
    l.jacobian.block<4, 4>(0, 0) = m.jacobian(x.head<4>());
    for (int k = 4; k < 6; ++k) {
      // The model is linear in each of its numbers: the central difference is exact.
      const double h = 0.5 * (1.0 + std::abs(x[k]));
      X plus = x, minus = x;
      plus[k] += h;
      minus[k] -= h;
      l.jacobian.col(k).head<4>() =
          (at(plus).coreDerivative(x.head<4>()) - at(minus).coreDerivative(x.head<4>())) /
          (2.0 * h);
    }
    l.jacobian.row(4) = two_parameter::gradient<kN>([&](const X& y) { return test(y); }, x);
    if (!l.jacobian.allFinite()) return std::nullopt;
    return l;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& p_;
  const model::ParameterInfo& q_;
  Test test_;
};

two_parameter::Line<kN> followFrom(const LineSystem& system, const FullModel::Core& state,
                                   double value, const model::ParameterInfo& parameter,
                                   const model::ParameterInfo& param2,
                                   const model::Parameters& base,
                                   const ContinuationSettings& settings) {
  X x;
  x << state, value, param2.of(base);
  return two_parameter::follow<kN>(system, x, parameter, param2, settings, kNewtonIterations,
                                   [](const X&) {});
}

}  // namespace

HopfLine continueHopfLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const model::ParameterInfo& param2, const FullModel::Core& hopfState,
                          double hopfValue, const ContinuationSettings& settings) {
  const LineSystem system(base, parameter, param2, Test::kHopf);
  const two_parameter::Line<kN> found =
      followFrom(system, hopfState, hopfValue, parameter, param2, base, settings);
  HopfLine line;
  for (const X& x : found.points) {
    line.points.push_back({.param = x[4],
                           .param2 = x[5],
                           .state = x.head<4>(),
                           .omega = criticalPair(system.at(x).jacobian(x.head<4>())).imag()});
  }
  line.stop = found.stop;
  if (!found.converged) {
    line.stop += " (omega = " + std::to_string(line.points.back().omega) +
                 " there; near 0: a Bogdanov-Takens point, or the end of the line)";
  }
  return line;
}

SpecialLine continueFoldLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                             const model::ParameterInfo& param2, const FullModel::Core& state,
                             double value, const ContinuationSettings& settings) {
  const LineSystem system(base, parameter, param2, Test::kFold);
  const two_parameter::Line<kN> found =
      followFrom(system, state, value, parameter, param2, base, settings);
  SpecialLine line{.name = "fold", .points = {}, .stop = found.stop};
  for (const X& x : found.points)
    line.points.push_back({.param = x[4], .param2 = x[5], .state = x.head<4>()});
  return line;
}

}  // namespace spp::analysis
