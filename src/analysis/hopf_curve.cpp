#include "analysis/hopf_curve.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/arclength.h"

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

class HopfSystem {
 public:
  HopfSystem(const model::Parameters& base, const model::ParameterInfo& p,
             const model::ParameterInfo& q)
      : base_(base), p_(p), q_(q) {}

  FullModel at(const X& x) const {
    model::Parameters m = base_;
    p_.of(m) = x[4];
    q_.of(m) = x[5];
    return FullModel(m);
  }
  double realPart(const X& x) const { return criticalPair(at(x).jacobian(x.head<4>())).real(); }

  std::optional<arclength::Linearisation<kN>> operator()(const X& x) const {
    arclength::Linearisation<kN> l;
    const FullModel m = at(x);
    l.residual.head<4>() = m.coreDerivative(x.head<4>());
    l.residual[4] = realPart(x);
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
    for (int k = 0; k < kN; ++k) {
      const double h = 1e-6 * (1.0 + std::abs(x[k]));
      X plus = x, minus = x;
      plus[k] += h;
      minus[k] -= h;
      l.jacobian(4, k) = (realPart(plus) - realPart(minus)) / (2.0 * h);
    }
    if (!l.jacobian.allFinite()) return std::nullopt;
    return l;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& p_;
  const model::ParameterInfo& q_;
};

HopfLinePoint pointOf(const HopfSystem& s, const X& x) {
  return {.param = x[4],
          .param2 = x[5],
          .state = x.head<4>(),
          .omega = criticalPair(s.at(x).jacobian(x.head<4>())).imag()};
}

std::string describe(const model::ParameterInfo& q, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s = %.10g", std::string(q.key).c_str(), value);
  return text;
}

}  // namespace

HopfLine continueHopfLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const model::ParameterInfo& param2, const FullModel::Core& hopfState,
                          double hopfValue, const ContinuationSettings& settings) {
  const HopfSystem system(base, parameter, param2);
  X x;
  x << hopfState, hopfValue, param2.of(base);
  // The Hopf point itself, at base's value of param2.
  X fixed = X::Zero();
  fixed[5] = 1.0;
  const auto first =
      arclength::correct<kN>(system, x, fixed, x, settings.tolerance, kNewtonIterations);
  if (!first) throw std::invalid_argument("no Hopf point near the start");
  x = *first;
  X direction = X::Zero();
  direction[5] = settings.to >= x[5] ? 1.0 : -1.0;
  auto l = system(x);
  if (!l) throw std::invalid_argument("no complex pair at the Hopf point");
  X t = arclength::tangent<kN>(l->jacobian, direction);
  HopfLine line;
  line.points.push_back(pointOf(system, x));
  double step = settings.step;
  while (static_cast<int>(line.points.size()) < settings.maxPoints) {
    const X predicted = x + step * t;
    int iterations = 0;
    const auto next = arclength::correct<kN>(system, predicted, t, predicted, settings.tolerance,
                                             kNewtonIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        line.stop = "no convergence beyond " + describe(param2, x[5]) +
                    " (omega = " + std::to_string(line.points.back().omega) +
                    " there; near 0: a Bogdanov-Takens point, or the end of the line)";
        return line;
      }
      continue;
    }
    if ((x[5] - settings.to) * ((*next)[5] - settings.to) <= 0.0) {
      X through = *next;
      through[5] = settings.to;
      if (const auto end = arclength::correct<kN>(system, through, fixed, through,
                                                  settings.tolerance, kNewtonIterations)) {
        line.points.push_back(pointOf(system, *end));
      }
      line.stop = "reached " + describe(param2, settings.to);
      return line;
    }
    l = system(*next);
    if (!l) {
      step *= 0.5;
      continue;
    }
    t = arclength::tangent<kN>(l->jacobian, t);
    x = *next;
    line.points.push_back(pointOf(system, x));
    if (!parameter.range.contains(x[4]) || !param2.range.contains(x[5])) {
      line.stop =
          "left the range of " + std::string(parameter.key) + " or " + std::string(param2.key);
      return line;
    }
    step = std::min({iterations <= 3   ? 1.3 * step
                     : iterations >= 6 ? 0.7 * step
                                       : step,
                     settings.maxStep});
  }
  line.stop = "stopped after " + std::to_string(settings.maxPoints) + " points";
  return line;
}

}  // namespace spp::analysis
