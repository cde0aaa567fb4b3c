#include "analysis/orbit_continuation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/arclength.h"
#include "analysis/two_parameter.h"
#include "integrate/rk4.h"
#include "model/angles.h"
#include "model/polar_view.h"

namespace spp::analysis {
namespace {

using model::FullModel;
using Core = FullModel::Core;
constexpr int kN = 6;  // (u0, T, p)
using Y = arclength::Vector<kN>;
using Linearisation = arclength::Linearisation<kN>;

// RK4 steps a unit of time: h = 0.005 puts the period of the paper's orbits
// (8 to 60) to 1e-10, and keeps a saddle's slow passage resolved.
constexpr double kStepsPerUnit = 200.0;
constexpr int kNewtonIterations = 10;
// The period this many times the first orbit's: the branch runs into a
// homoclinic orbit (or the orbit has become too long to shoot).
constexpr double kHomoclinicGrowth = 12.0;
// Periods the classifier is given to name an orbit.
constexpr int kClassifiedPeriods = 8;

// The orbit, its monodromy M = d phi_T / d u0, d phi_T / d p, and its means,
// integrated together: (x, y, u, M (16, by columns), w = d u / d p, the
// integrals of |v| and s).
struct Variational {
  using State = Eigen::Matrix<double, 28, 1>;
  FullModel model, plus, minus;
  double h;

  void derivative(const State& y, State& d) const {
    const Core u = y.segment<4>(2);
    const Eigen::Matrix4d j = model.jacobian(u);
    d[0] = u[0];
    d[1] = u[1];
    d.segment<4>(2) = model.coreDerivative(u);
    Eigen::Map<Eigen::Matrix4d>(d.data() + 6) = j * Eigen::Map<const Eigen::Matrix4d>(y.data() + 6);
    // The model is linear in each of its numbers: the central difference is exact.
    d.segment<4>(22) =
        j * y.segment<4>(22) + (plus.coreDerivative(u) - minus.coreDerivative(u)) / (2.0 * h);
    d[26] = u.head<2>().norm();
    d[27] = 2.0 * u.tail<2>().norm();
  }
};

struct Shot {
  Core end, slope, byParameter;
  Eigen::Matrix4d monodromy;
  double vMean, sMean;
  Eigen::Vector2d drift;
};

class Orbits {
 public:
  Orbits(const model::Parameters& base, const model::ParameterInfo& parameter)
      : base_(base), parameter_(parameter) {}

  FullModel at(double value) const {
    model::Parameters p = base_;
    parameter_.of(p) = value;
    return FullModel(p);
  }
  model::Parameters parametersAt(double value) const {
    model::Parameters p = base_;
    parameter_.of(p) = value;
    return p;
  }

  std::optional<Shot> shoot(const Core& u0, double period, double value) const {
    if (!(period > 0.0) || !std::isfinite(period)) return std::nullopt;
    const double h = 0.5 * (1.0 + std::abs(value));
    const Variational v{at(value), at(value + h), at(value - h), h};
    const auto steps = static_cast<long>(std::ceil(period * kStepsPerUnit));
    const double dt = period / static_cast<double>(steps);
    Variational::State y = Variational::State::Zero(), f, next;
    y.segment<4>(2) = u0;
    Eigen::Map<Eigen::Matrix4d>(y.data() + 6).setIdentity();
    for (long k = 0; k < steps; ++k) {
      v.derivative(y, f);
      integrate::rk4Step(v, y, f, dt, next);
      y = next;
    }
    if (!y.allFinite()) return std::nullopt;
    Shot s;
    s.end = y.segment<4>(2);
    s.slope = v.model.coreDerivative(s.end);
    s.monodromy = Eigen::Map<const Eigen::Matrix4d>(y.data() + 6);
    s.byParameter = y.segment<4>(22);
    s.vMean = y[26] / period;
    s.sMean = y[27] / period;
    s.drift = y.head<2>();
    return s;
  }

  // phi_T(u0) - u0 = 0 and the phase condition against `anchor`.
  std::optional<Linearisation> operator()(const Y& x) const {
    const std::optional<Shot> s = shoot(x.head<4>(), x[4], x[5]);
    if (!s) return std::nullopt;
    Linearisation l;
    l.residual.head<4>() = s->end - x.head<4>();
    l.residual[4] = anchorSlope_.dot(x.head<4>() - anchor_);
    l.jacobian.setZero();
    l.jacobian.block<4, 4>(0, 0) = s->monodromy - Eigen::Matrix4d::Identity();
    l.jacobian.col(4).head<4>() = s->slope;
    l.jacobian.col(5).head<4>() = s->byParameter;
    l.jacobian.block<1, 4>(4, 0) = anchorSlope_.transpose();
    return l;
  }

  // The phase condition's orbit point: the last accepted orbit's.
  void anchorAt(const Y& x) {
    anchor_ = x.head<4>();
    anchorSlope_ = at(x[5]).coreDerivative(anchor_);
  }
  void anchorAt(const Core& anchor, const Core& slope) {
    anchor_ = anchor;
    anchorSlope_ = slope;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& parameter_;
  Core anchor_ = Core::Zero(), anchorSlope_ = Core::Zero();
};

// The trivial multiplier is the one closest to 1 (its eigenvector the flow).
void splitMultipliers(const Eigen::Matrix4d& m, OrbitPoint& p) {
  const Eigen::Vector4cd mu = Eigen::EigenSolver<Eigen::Matrix4d>(m).eigenvalues();
  int trivial = 0;
  for (int i = 1; i < 4; ++i) {
    if (std::abs(mu[i] - 1.0) < std::abs(mu[trivial] - 1.0)) trivial = i;
  }
  p.trivial = mu[trivial];
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i != trivial) p.multipliers[k++] = mu[i];
  }
  p.stable = p.largestMultiplier() < 1.0;
}

// The orbit run for a few periods and named by the classifier.
Classification classifyOrbit(const Orbits& orbits, const OrbitPoint& p) {
  const FullModel model = orbits.at(p.param);
  const auto perPeriod = static_cast<long>(std::ceil(p.period * kStepsPerUnit / 2.0)) * 2;
  const double dt = p.period / static_cast<double>(perPeriod);
  FullModel::State y, f, next;
  y << 0.0, 0.0, p.state;
  model::PolarView polar;
  std::vector<TrajectorySample> samples;
  for (long k = 0; k <= kClassifiedPeriods * perPeriod; ++k) {
    if (k % 2 == 0) {
      const model::PolarState q =
          polar(y[FullModel::kV1], y[FullModel::kV2], y[FullModel::kS11], y[FullModel::kS12]);
      samples.push_back({static_cast<double>(k) * dt, y[FullModel::kX], y[FullModel::kY], q.v,
                         q.phi, q.psi, q.s});
    }
    model.derivative(y, f);
    integrate::rk4Step(model, y, f, dt, next);
    y = next;
  }
  return classifyTrajectory(samples, orbits.parametersAt(p.param));
}

OrbitPoint pointAt(const Orbits& orbits, const Y& x) {
  OrbitPoint p;
  p.param = x[5];
  p.state = x.head<4>();
  p.period = x[4];
  if (const std::optional<Shot> s = orbits.shoot(p.state, p.period, p.param)) {
    splitMultipliers(s->monodromy, p);
    p.vMean = s->vMean;
    p.sMean = s->sMean;
    p.drift = s->drift;
  }
  p.motion = classifyOrbit(orbits, p);
  return p;
}

// Test functions of the nontrivial multipliers: real-valued, 0 where a real
// one crosses -1 (period doubling) or a pair's product crosses 1 (a complex
// pair on the unit circle: torus).
double periodDoublingTest(const Eigen::Vector3cd& mu) {
  return ((mu[0] + 1.0) * (mu[1] + 1.0) * (mu[2] + 1.0)).real();
}
double torusTest(const Eigen::Vector3cd& mu) {
  return ((mu[0] * mu[1] - 1.0) * (mu[0] * mu[2] - 1.0) * (mu[1] * mu[2] - 1.0)).real();
}
bool complexPairOnCircle(const Eigen::Vector3cd& mu) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(mu[i].imag()) > 1e-6 && std::abs(std::abs(mu[i]) - 1.0) < 1e-5) return true;
  }
  return false;
}

// Where a branch whose period grows as T = c - ln|p - p_h| / lambda ends:
// p_h from the last points by least squares over p_h (a scan, then golden
// section), searched beyond the last point in the branch's direction.
double homoclinicEnd(const std::vector<OrbitPoint>& points) {
  const std::size_t n = std::min<std::size_t>(points.size(), 6);
  const auto tail = points.end() - static_cast<std::ptrdiff_t>(n);
  const double last = points.back().param;
  const double direction = last >= tail->param ? 1.0 : -1.0;
  const double spread = std::max(std::abs(last - tail->param), 1e-12);
  auto misfit = [&](double d) {
    // Linear regression of T against ln d_i, d_i = |p_h - p_i|.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (auto it = tail; it != points.end(); ++it) {
      const double lx = std::log(std::abs(last + direction * d - it->param));
      sx += lx;
      sy += it->period;
      sxx += lx * lx;
      sxy += lx * it->period;
    }
    const double m = static_cast<double>(n);
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    const double offset = (sy - slope * sx) / m;
    double r = 0;
    for (auto it = tail; it != points.end(); ++it) {
      const double e =
          offset + slope * std::log(std::abs(last + direction * d - it->param)) - it->period;
      r += e * e;
    }
    return r;
  };
  double best = spread, bestMisfit = misfit(spread);
  for (double d = 1e-14 * (1.0 + std::abs(last)); d < 10.0 * spread; d *= 1.2) {
    const double r = misfit(d);
    if (r < bestMisfit) best = d, bestMisfit = r;
  }
  double lo = best / 1.2, hi = best * 1.2;
  for (int k = 0; k < 100; ++k) {
    const double a = lo + 0.382 * (hi - lo), b = lo + 0.618 * (hi - lo);
    if (misfit(a) < misfit(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return last + direction * 0.5 * (lo + hi);
}

// A special point of a branch of cycles in two parameters: Z = (u0, T, p, q),
// the equations of the orbit and a test function that is 0 on the line:
// for a fold of cycles det d(phi_T - u0, phase)/d(u0, T), singular where the
// branch turns; for a period doubling mu + 1, mu the real multiplier nearest
// -1; for a torus |mu|^2 - 1, mu the complex one nearest the unit circle.
constexpr int kLineN = 7;
using Z = arclength::Vector<kLineN>;

class OrbitLineSystem {
 public:
  OrbitLineSystem(const model::Parameters& base, const model::ParameterInfo& p,
                  const model::ParameterInfo& q, OrbitSpecialType type)
      : base_(base), p_(p), q_(q), type_(type) {}

  Orbits orbitsAt(double qValue) const {
    model::Parameters m = base_;
    q_.of(m) = qValue;
    Orbits o(m, p_);
    o.anchorAt(anchor_, anchorSlope_);
    return o;
  }
  void accept(const Z& z) {
    anchor_ = z.head<4>();
    anchorSlope_ = orbitsAt(z[6]).at(z[5]).coreDerivative(anchor_);
  }

  double test(const Z& z) const {
    const Orbits o = orbitsAt(z[6]);
    if (type_ == OrbitSpecialType::kFoldOfCycles) {
      const std::optional<Linearisation> l = o(z.head<6>());
      return l ? l->jacobian.leftCols<5>().determinant() : NAN;
    }
    const std::optional<Shot> s = o.shoot(z.head<4>(), z[4], z[5]);
    if (!s) return NAN;
    OrbitPoint p;
    splitMultipliers(s->monodromy, p);
    double best = NAN;
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> mu = p.multipliers[i];
      const double g = type_ == OrbitSpecialType::kPeriodDoubling
                           ? (std::abs(mu.imag()) < 1e-9 ? mu.real() + 1.0 : NAN)
                           : (std::abs(mu.imag()) > 1e-9 ? std::norm(mu) - 1.0 : NAN);
      if (std::isfinite(g) && !(std::abs(g) >= std::abs(best))) best = g;
    }
    return best;
  }

  std::optional<arclength::Linearisation<kLineN>> operator()(const Z& z) const {
    const std::optional<Linearisation> l = orbitsAt(z[6])(z.head<6>());
    if (!l) return std::nullopt;
    arclength::Linearisation<kLineN> out;
    out.residual.head<5>() = l->residual;
    out.residual[5] = test(z);
    if (!out.residual.allFinite()) return std::nullopt;
    out.jacobian.setZero();
    out.jacobian.topLeftCorner<5, 6>() = l->jacobian;
    // d/dq of the orbit's equations: phi_T is not linear in q, so a small step.
    const double h = 1e-6 * (1.0 + std::abs(z[6]));
    const auto up = orbitsAt(z[6] + h)(z.head<6>()), down = orbitsAt(z[6] - h)(z.head<6>());
    if (!up || !down) return std::nullopt;
    out.jacobian.col(6).head<5>() = (up->residual - down->residual) / (2.0 * h);
    out.jacobian.row(5) = two_parameter::gradient<kLineN>([&](const Z& y) { return test(y); }, z);
    if (!out.jacobian.allFinite()) return std::nullopt;
    return out;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& p_;
  const model::ParameterInfo& q_;
  OrbitSpecialType type_;
  Core anchor_ = Core::Zero(), anchorSlope_ = Core::Zero();
};

std::string describeValue(const model::ParameterInfo& parameter, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s = %.10g", std::string(parameter.key).c_str(), value);
  return text;
}

}  // namespace

std::string_view toString(OrbitSpecialType t) {
  switch (t) {
    case OrbitSpecialType::kFoldOfCycles:
      return "fold-of-cycles";
    case OrbitSpecialType::kPeriodDoubling:
      return "period-doubling";
    case OrbitSpecialType::kTorus:
      return "torus";
    case OrbitSpecialType::kHomoclinic:
      return "homoclinic";
  }
  return "?";
}

OrbitGuess orbitNearHopf(const model::Parameters& base, const model::ParameterInfo& parameter,
                         const Core& hopfState, double hopfValue, double amplitude) {
  model::Parameters at = base;
  parameter.of(at) = hopfValue;
  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(FullModel(at).jacobian(hopfState));
  // The pair nearest the imaginary axis, taken with Im > 0.
  int pair = -1;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> mu = eigen.eigenvalues()[i];
    if (mu.imag() > 1e-9 &&
        (pair < 0 || std::abs(mu.real()) < std::abs(eigen.eigenvalues()[pair].real()))) {
      pair = i;
    }
  }
  if (pair < 0) throw std::invalid_argument("the point has no complex pair of eigenvalues");
  const double omega = eigen.eigenvalues()[pair].imag();
  Eigen::Vector4cd q = eigen.eigenvectors().col(pair);
  // Turn q's phase so that Re q . Im q = 0: then Re q and Im q are the axes
  // of the small ellipse the orbit is near the Hopf point.
  const double a = q.real().squaredNorm() - q.imag().squaredNorm();
  const double b = 2.0 * q.real().dot(q.imag());
  q *= std::polar(1.0, -0.5 * std::atan2(b, a));
  const Core axis = q.real().normalized();

  Orbits orbits(at, parameter);
  Y x;
  x << hopfState + amplitude * axis, 2.0 * M_PI / omega, hopfValue;
  orbits.anchorAt(x);
  Y normal = Y::Zero();
  normal.head<4>() = axis;
  const auto found =
      arclength::correct<kN>(orbits, x, normal, x, 1e-12, 2 * kNewtonIterations);
  if (!found) throw std::invalid_argument("shooting finds no orbit near the Hopf point");
  return {.param = (*found)[5], .state = found->head<4>(), .period = (*found)[4]};
}

OrbitGuess orbitNearPeriodDoubling(const model::Parameters& base,
                                   const model::ParameterInfo& parameter, const Core& state,
                                   double period, double value, double amplitude) {
  model::Parameters at = base;
  parameter.of(at) = value;
  Orbits orbits(at, parameter);
  Y x;
  x << state, period, value;
  orbits.anchorAt(x);
  // The stored orbit, to the file's digits, converged again at its value.
  Y fixed = Y::Zero();
  fixed[5] = 1.0;
  const auto orbit = arclength::correct<kN>(orbits, x, fixed, x, 1e-12, 2 * kNewtonIterations);
  if (!orbit) throw std::invalid_argument("shooting finds no orbit at the point");
  const std::optional<Shot> shot = orbits.shoot(orbit->head<4>(), (*orbit)[4], value);
  if (!shot) throw std::invalid_argument("the orbit blows up");
  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(shot->monodromy);
  int flip = 0;
  for (int i = 1; i < 4; ++i) {
    if (std::abs(eigen.eigenvalues()[i] + 1.0) < std::abs(eigen.eigenvalues()[flip] + 1.0))
      flip = i;
  }
  if (std::abs(eigen.eigenvalues()[flip] + 1.0) > 1e-3)
    throw std::invalid_argument("the orbit has no multiplier near -1");
  const Core w = eigen.eigenvectors().col(flip).real().normalized();
  x << orbit->head<4>() + amplitude * w, 2.0 * (*orbit)[4], value;
  orbits.anchorAt(x);
  Y normal = Y::Zero();
  normal.head<4>() = w;
  const auto found = arclength::correct<kN>(orbits, x, normal, x, 1e-12, 2 * kNewtonIterations);
  if (!found) throw std::invalid_argument("shooting finds no doubled orbit near the point");
  return {.param = (*found)[5], .state = found->head<4>(), .period = (*found)[4]};
}

OrbitBranch continueOrbit(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const Core& start, double period, const ContinuationSettings& settings) {
  Orbits orbits(base, parameter);
  const double from = parameter.of(base);
  Y x;
  x << start, period, from;
  orbits.anchorAt(x);
  // The orbit itself, at the scene's value of the parameter.
  Y fixed = Y::Zero();
  fixed[5] = 1.0;
  const auto first = arclength::correct<kN>(orbits, x, fixed, x, settings.tolerance,
                                            kNewtonIterations);
  if (!first) throw std::invalid_argument("shooting finds no periodic orbit near the start");
  x = *first;
  orbits.anchorAt(x);
  Y direction = Y::Zero();
  direction[5] = settings.to >= from ? 1.0 : -1.0;
  Y t = arclength::tangent<kN>(orbits(x)->jacobian, direction);

  OrbitBranch branch;
  branch.points.push_back(pointAt(orbits, x));
  const double firstPeriod = x[4];
  double step = settings.step;
  auto tests = [&](const OrbitPoint& p, const Y& tangent) {
    return std::array<double, 3>{tangent[5], periodDoublingTest(p.multipliers),
                                 torusTest(p.multipliers)};
  };
  std::array<double, 3> before = tests(branch.points.back(), t);
  while (static_cast<int>(branch.points.size()) < settings.maxPoints) {
    const Y predicted = x + step * t;
    int iterations = 0;
    const auto next = arclength::correct<kN>(orbits, predicted, t, predicted, settings.tolerance,
                                             kNewtonIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        branch.stop = "no convergence beyond " + describeValue(parameter, x[5]);
        return branch;
      }
      continue;
    }
    const auto l = orbits(*next);
    if (!l) {
      step *= 0.5;
      continue;
    }
    const Y tNext = arclength::tangent<kN>(l->jacobian, t);
    const OrbitPoint point = pointAt(orbits, *next);
    const std::array<double, 3> after = tests(point, tNext);
    const OrbitSpecialType types[] = {OrbitSpecialType::kFoldOfCycles,
                                      OrbitSpecialType::kPeriodDoubling, OrbitSpecialType::kTorus};
    for (int k = 0; k < 3; ++k) {
      if ((before[k] < 0.0) == (after[k] < 0.0)) continue;
      auto test = [&](const Y& at, const Y& tangent) {
        if (k == 0) return tangent[5];
        OrbitPoint q;
        if (const auto s = orbits.shoot(at.head<4>(), at[4], at[5])) splitMultipliers(s->monodromy, q);
        return k == 1 ? periodDoublingTest(q.multipliers) : torusTest(q.multipliers);
      };
      const auto found = arclength::locate<kN>(orbits, x, t, step, test, settings.tolerance,
                                               kNewtonIterations);
      if (!found) continue;
      OrbitSpecialPoint s{.type = types[k], .at = pointAt(orbits, *found),
                          .after = branch.points.size() - 1};
      if (types[k] == OrbitSpecialType::kTorus && !complexPairOnCircle(s.at.multipliers)) continue;
      branch.special.push_back(s);
    }
    if ((x[5] - settings.to) * ((*next)[5] - settings.to) <= 0.0) {
      const auto end = arclength::correct<kN>(orbits, *next, fixed,
                                              (Y() << next->head<5>(), settings.to).finished(),
                                              settings.tolerance, kNewtonIterations);
      if (end) branch.points.push_back(pointAt(orbits, *end));
      branch.stop = "reached " + describeValue(parameter, settings.to);
      return branch;
    }
    x = *next;
    t = tNext;
    before = after;
    orbits.anchorAt(x);
    branch.points.push_back(point);
    if (x[4] > kHomoclinicGrowth * firstPeriod) {
      OrbitSpecialPoint s{.type = OrbitSpecialType::kHomoclinic, .at = point,
                          .after = branch.points.size() - 1};
      s.at.param = homoclinicEnd(branch.points);
      branch.special.push_back(s);
      branch.stop = "the period grew to " + std::to_string(x[4]) +
                    ": a homoclinic orbit ends the branch at " +
                    describeValue(parameter, s.at.param);
      return branch;
    }
    if (!parameter.range.contains(x[5])) {
      branch.stop = "left the range of " + std::string(parameter.key);
      return branch;
    }
    step = std::min({iterations <= 3 ? 1.3 * step : iterations >= 6 ? 0.7 * step : step,
                     settings.maxStep});
  }
  branch.stop = "stopped after " + std::to_string(settings.maxPoints) + " points";
  return branch;
}

SpecialLine continueOrbitSpecialLine(const model::Parameters& base,
                                     const model::ParameterInfo& parameter,
                                     const model::ParameterInfo& param2, OrbitSpecialType type,
                                     const Core& state, double period, double value,
                                     const ContinuationSettings& settings) {
  if (type == OrbitSpecialType::kHomoclinic)
    throw std::invalid_argument("a homoclinic end is not followed in two parameters");
  OrbitLineSystem system(base, parameter, param2, type);
  Z z;
  z << state, period, value, param2.of(base);
  system.accept(z);
  const two_parameter::Line<kLineN> found = two_parameter::follow<kLineN>(
      system, z, parameter, param2, settings, kNewtonIterations,
      [&](const Z& x) { system.accept(x); });
  SpecialLine line{.name = std::string(toString(type)), .points = {}, .stop = found.stop};
  for (const Z& x : found.points) {
    line.points.push_back(
        {.param = x[5], .param2 = x[6], .state = x.head<4>(), .period = x[4]});
  }
  return line;
}

}  // namespace spp::analysis
