#include "analysis/orbit_continuation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "analysis/arclength.h"
#include "analysis/continuation_flows.h"
#include "analysis/two_parameter.h"
#include "integrate/rk4.h"
#include "util/number_text.h"
#include "util/stop.h"

namespace spp::analysis {
namespace {

// RK4 steps a unit of time: h = 0.005 puts the period of the paper's orbits
// (8 to 60) to 1e-10, and keeps a saddle's slow passage resolved.
constexpr double kStepsPerUnit = 200.0;
constexpr int kNewtonIterations = 10;
// The period this many times the first orbit's: the branch runs into a
// homoclinic orbit (or the orbit has become too long to shoot).
constexpr double kHomoclinicGrowth = 12.0;
// Or the branch stalls with its tangent this close to the period's axis
// (dp/dT ~ exp(-lambda T) on the approach).
constexpr double kHomoclinicSlope = 1e-6;
// And its orbit passes a saddle this near (passesASaddle).
constexpr double kSaddleReach = 0.5;
// Periods the classifier is given to name an orbit.
constexpr int kClassifiedPeriods = 8;
// A branch followed on a mirror's half map ends before its largest
// multiplier passes this: about where the full period's equations stall
// (Fig 4's zigzag-2s at 1.7e4 to 6e5), where the other multipliers still
// keep ten digits. Beyond it lie crawls: gravity's zigzag-1 below its torus
// ran on to 2.5e9, 1,059 orbits and 52 s over 0.02 in g.
constexpr double kLargestMultiplier = 1e6;

// The orbit, its monodromy M = d phi_T / d u0, d phi_T / d p, and its means,
// integrated together: (x, y, u, M (D x D, by columns), w = d u / d p, the
// integrals of |v| and s).
template <class Flow>
struct Variational {
  static constexpr int kD = Flow::kDim;
  static constexpr int kU = 2, kM = kU + kD, kW = kM + kD * kD, kMeans = kW + kD;
  using State = Eigen::Matrix<double, kMeans + 2, 1>;
  using U = typename Flow::U;
  using J = typename Flow::J;
  Flow model, plus, minus;
  double h;

  void derivative(const State& y, State& d) const {
    const U u = y.template segment<kD>(kU);
    const J j = model.jacobian(u);
    d.template head<2>() = model.velocity(u);
    d.template segment<kD>(kU) = model.derivative(u);
    Eigen::Map<J>(d.data() + kM) = j * Eigen::Map<const J>(y.data() + kM);
    d.template segment<kD>(kW) =
        j * y.template segment<kD>(kW) + (plus.derivative(u) - minus.derivative(u)) / (2.0 * h);
    d[kMeans] = model.speed(u);
    d[kMeans + 1] = model.deformation(u);
  }
};

template <class Flow>
struct Shot {
  typename Flow::U end, slope, byParameter;
  typename Flow::J monodromy;
  double vMean, sMean;
  Eigen::Vector2d drift;
};

template <class Flow>
class Orbits {
 public:
  static constexpr int kD = Flow::kDim;
  static constexpr int kN = kD + 2;  // (u0, T, p)
  using U = typename Flow::U;
  using J = typename Flow::J;
  using Y = arclength::Vector<kN>;

  Orbits(const model::Parameters& base, const model::ParameterInfo& parameter)
      : base_(base), parameter_(parameter) {}

  Flow at(double value) const { return Flow(parametersAt(value)); }
  model::Parameters parametersAt(double value) const {
    model::Parameters p = base_;
    parameter_.of(p) = value;
    return p;
  }

  std::optional<Shot<Flow>> shoot(const U& u0, double period, double value) const {
    if (!(period > 0.0) || !std::isfinite(period)) return std::nullopt;
    using V = Variational<Flow>;
    const double h = flows::parameterStep<Flow>(value);
    const V v{at(value), at(value + h), at(value - h), h};
    const auto steps = static_cast<long>(std::ceil(period * kStepsPerUnit));
    const double dt = period / static_cast<double>(steps);
    typename V::State y = V::State::Zero(), f, next;
    y.template segment<kD>(V::kU) = u0;
    Eigen::Map<J>(y.data() + V::kM).setIdentity();
    for (long k = 0; k < steps; ++k) {
      // Ctrl-C within a shooting, not after a branch of them (a long orbit
      // is seconds of them): every 16384 steps, as a simulation asks.
      if ((k & 0x3fff) == 0x3fff) util::throwIfStopped();
      v.derivative(y, f);
      integrate::rk4Step(v, y, f, dt, next);
      y = next;
    }
    if (!y.allFinite()) return std::nullopt;
    Shot<Flow> s;
    s.end = y.template segment<kD>(V::kU);
    s.slope = v.model.derivative(s.end);
    s.monodromy = Eigen::Map<const J>(y.data() + V::kM);
    s.byParameter = y.template segment<kD>(V::kW);
    s.vMean = y[V::kMeans] / period;
    s.sMean = y[V::kMeans + 1] / period;
    s.drift = y.template head<2>();
    return s;
  }

  // An orbit that is its own mirror image half a period on, sigma
  // phi_{T/2}(u0) = u0 (the electric zigzag-2, sigma the reflection x -> -x),
  // is a fixed point of the half-period map sigma phi_{T/2}: with the mirror
  // set, the shooting equations are that map's (the end, slope d/dT,
  // monodromy and d/dp below are its own; the means and drift stay a half
  // period's). Its multipliers lambda square to M's, and the pitchfork of
  // cycles that breaks the symmetry is lambda = -1 (mu = +1): a period
  // doubling of the half map, regular in its equations, where the full
  // period's are singular.
  void setMirror(const J& sigma) { mirror_ = sigma; }
  std::optional<Shot<Flow>> shootMap(const U& u0, double period, double value) const {
    if (!mirror_) return shoot(u0, period, value);
    std::optional<Shot<Flow>> s = shoot(u0, 0.5 * period, value);
    if (!s) return s;
    s->end = *mirror_ * s->end;
    s->slope = 0.5 * (*mirror_ * s->slope);
    s->monodromy = *mirror_ * s->monodromy;
    s->byParameter = *mirror_ * s->byParameter;
    return s;
  }

  // phi_T(u0) - u0 - turns = 0 (or the mirror's half map's) and the phase
  // condition against `anchor`.
  std::optional<arclength::Linearisation<kN>> operator()(const Y& x) const {
    const std::optional<Shot<Flow>> s = shootMap(x.template head<kD>(), x[kD], x[kD + 1]);
    if (!s) return std::nullopt;
    arclength::Linearisation<kN> l;
    l.residual.template head<kD>() = s->end - x.template head<kD>() - turns_;
    l.residual[kD] = anchorSlope_.dot(x.template head<kD>() - anchor_);
    l.jacobian.setZero();
    l.jacobian.template block<kD, kD>(0, 0) = s->monodromy - J::Identity();
    l.jacobian.col(kD).template head<kD>() = s->slope;
    l.jacobian.col(kD + 1).template head<kD>() = s->byParameter;
    l.jacobian.template block<1, kD>(kD, 0) = anchorSlope_.transpose();
    return l;
  }

  // The phase condition's orbit point: the last accepted orbit's.
  void anchorAt(const Y& x) {
    anchor_ = x.template head<kD>();
    anchorSlope_ = at(x[kD + 1]).derivative(anchor_);
  }
  void anchorAt(const U& anchor, const U& slope) {
    anchor_ = anchor;
    anchorSlope_ = slope;
  }
  // The same orbits, anchor and turns at other numbers of the model.
  Orbits withBase(const model::Parameters& base) const {
    Orbits o = *this;
    o.base_ = base;
    return o;
  }

  // The whole turns an angle makes over one period from the guess x, held
  // for the branch: the angles' gain, rounded to their periods.
  void windAt(const Y& x) {
    turns_.setZero();
    winding_ = {0, 0};
    const std::optional<Shot<Flow>> s = shoot(x.template head<kD>(), x[kD], x[kD + 1]);
    if (!s) return;
    for (int i = 0; i < kD; ++i) {
      const double period = Flow::kPeriods[static_cast<std::size_t>(i)];
      if (period == 0.0) continue;
      const double n = std::round((s->end[i] - x[i]) / period);
      turns_[i] = n * period;
      if (i < 2) winding_[static_cast<std::size_t>(i)] = static_cast<int>(n);
    }
  }
  const std::array<int, 2>& winding() const { return winding_; }

 private:
  model::Parameters base_;
  const model::ParameterInfo& parameter_;
  U anchor_ = U::Zero(), anchorSlope_ = U::Zero(), turns_ = U::Zero();
  std::array<int, 2> winding_{0, 0};
  std::optional<J> mirror_;
};

// The mirrors of Flow::kMirrors that the orbit (u0, period) at `value` is
// its own image under half a period on, among those the equations keep.
// Kept: f(sigma u) = sigma f(u), checked at the orbit's point and at an
// arbitrary one (a force that breaks the mirror is a constant term, wrong
// everywhere). Its image: sigma phi_{T/2}(u0) = u0 to 1e-6 of the orbit's
// size (a converged orbit closes to the shooting's 1e-10). An orbit inside
// an invariant plane can keep two.
template <class Flow>
std::vector<typename Flow::J> mirrorsOf(const Orbits<Flow>& orbits, const typename Flow::U& u0,
                                        double period, double value) {
  using U = typename Flow::U;
  using J = typename Flow::J;
  std::vector<J> found;
  const Flow flow = orbits.at(value);
  const std::optional<Shot<Flow>> half = orbits.shoot(u0, 0.5 * period, value);
  if (!half) return found;
  U arbitrary;
  for (int i = 0; i < Flow::kDim; ++i) arbitrary[i] = 0.3 + 0.17 * i;
  for (const auto& signs : Flow::kMirrors) {
    const J sigma = Eigen::Map<const U>(signs.data()).asDiagonal();
    bool kept = true;
    for (const U& u : {u0, arbitrary}) {
      const U f = flow.derivative(u);
      kept = kept && (flow.derivative(sigma * u) - sigma * f).norm() <= 1e-12 * (1.0 + f.norm());
    }
    if (kept && (sigma * half->end - u0).norm() <= 1e-6 * (1.0 + u0.norm())) found.push_back(sigma);
  }
  return found;
}

// The trivial multiplier is the one closest to 1 (its eigenvector the flow).
template <class J>
void splitMultipliers(const J& m, OrbitPoint& p) {
  const Eigen::VectorXcd mu = Eigen::EigenSolver<J>(m).eigenvalues();
  const auto n = static_cast<int>(mu.size());
  int trivial = 0;
  for (int i = 1; i < n; ++i) {
    if (std::abs(mu[i] - 1.0) < std::abs(mu[trivial] - 1.0)) trivial = i;
  }
  p.trivial = mu[trivial];
  p.multipliers.resize(n - 1);
  for (int i = 0, k = 0; i < n; ++i) {
    if (i != trivial) p.multipliers[k++] = mu[i];
  }
  p.stable = p.largestMultiplier() < 1.0;
}

// (x, y, u): the flow with the position, for the classifier's run.
template <class Flow>
struct WithPosition {
  static constexpr int kD = Flow::kDim;
  using State = Eigen::Matrix<double, kD + 2, 1>;
  const Flow& flow;
  void derivative(const State& y, State& d) const {
    const typename Flow::U u = y.template tail<kD>();
    d.template head<2>() = flow.velocity(u);
    d.template tail<kD>() = flow.derivative(u);
  }
};

// The flow alone, as integrate::rk4Step takes it.
template <class Flow>
struct StateOnly {
  using State = typename Flow::U;
  const Flow& flow;
  void derivative(const State& y, State& d) const { d = flow.derivative(y); }
};

// The orbit named by the classifier from a few periods of it: one period
// integrated from u0 (the shooting's own steps, so that it closes on u0 to
// Newton's tolerance) and repeated, its position moved on by the drift and
// its angles by their turns each period. Repeated rather than run on: an
// unstable orbit run for eight periods leaves itself (by a factor |mu|^8)
// and would be named as whatever it goes to.
template <class Flow>
Classification classifyOrbit(const Orbits<Flow>& orbits, const OrbitPoint& p) {
  constexpr int kD = Flow::kDim;
  const Flow model = orbits.at(p.param);
  const WithPosition<Flow> system{model};
  const auto perPeriod = static_cast<long>(std::ceil(p.period * kStepsPerUnit / 2.0)) * 2;
  const double dt = p.period / static_cast<double>(perPeriod);
  typename WithPosition<Flow>::State y, f, next;
  y << 0.0, 0.0, p.state;
  std::vector<TrajectorySample> period;
  for (long k = 0; k < perPeriod; ++k) {
    if (k % 2 == 0) {
      const model::PolarState q = model.polar(y.template tail<kD>());
      period.push_back({static_cast<double>(k) * dt, y[0], y[1], q.v, q.phi, q.psi, q.s});
    }
    system.derivative(y, f);
    integrate::rk4Step(system, y, f, dt, next);
    y = next;
  }
  // The drift a period; the angles' turns (the reduced equations' winding:
  // the full flow's polar angles are read afresh each sample, in their
  // ranges, and close with u).
  const double dx = y[0], dy = y[1];
  const double phiTurn = Flow::kPeriods[0] * p.winding[0];
  const double psiTurn = Flow::kDim > 1 ? Flow::kPeriods[1] * p.winding[1] : 0.0;
  std::vector<TrajectorySample> samples;
  samples.reserve(period.size() * kClassifiedPeriods + 1);
  for (int j = 0; j <= kClassifiedPeriods; ++j) {
    for (const TrajectorySample& q : period) {
      if (j == kClassifiedPeriods && q.t > 0.0) break;  // the last period's first sample closes it
      samples.push_back({q.t + j * p.period, q.x + j * dx, q.y + j * dy, q.v, q.phi + j * phiTurn,
                         q.psi + j * psiTurn, q.s});
    }
  }
  return classifyTrajectory(samples, orbits.parametersAt(p.param));
}

template <class Flow>
OrbitPoint pointAt(const Orbits<Flow>& orbits, const typename Orbits<Flow>::Y& x) {
  constexpr int kD = Flow::kDim;
  OrbitPoint p;
  p.param = x[kD + 1];
  p.state = x.template head<kD>();
  p.period = x[kD];
  p.winding = orbits.winding();
  if (const auto s = orbits.shoot(x.template head<kD>(), p.period, p.param)) {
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
// pair on the unit circle: torus; none with one multiplier, in the plane).
// A real one through +1 is a fold of cycles (the tangent's p component) or a
// branch point, which the multipliers cannot place: the trivial one sits
// beside it, 1 only to the shooting's truncation error (5e-5), and the two
// trade places. Its test is the bordered Jacobian's determinant instead, as
// for equilibria: det [DG; t^T], t oriented continuously, keeps its sign
// through a fold and changes it where another branch crosses.
double periodDoublingTest(const Eigen::VectorXcd& mu) {
  std::complex<double> product = 1.0;
  for (int i = 0; i < mu.size(); ++i) product *= mu[i] + 1.0;
  return product.real();
}
double torusTest(const Eigen::VectorXcd& mu) {
  std::complex<double> product = 1.0;
  for (int i = 0; i < mu.size(); ++i) {
    for (int j = i + 1; j < mu.size(); ++j) product *= mu[i] * mu[j] - 1.0;
  }
  return product.real();
}
bool complexPairOnCircle(const Eigen::VectorXcd& mu) {
  for (int i = 0; i < mu.size(); ++i) {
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

// Whether the orbit passes a saddle: from its slowest point, where a
// homoclinic orbit lingers, Newton's method reaches an equilibrium with
// eigenvalues on both sides of the imaginary axis within kSaddleReach of
// it. The reduced saddle at gamma = 3, kappa = 0.75 is weak (its
// eigenvalues 0.96 and -0.13), so the last orbit of its branch, 1e-14 from
// the end, still passes 0.01 to 0.1 from it: nearness alone tells little.
template <class Flow>
bool passesASaddle(const Orbits<Flow>& orbits, const OrbitPoint& p) {
  using U = typename Flow::U;
  using J = typename Flow::J;
  const Flow flow = orbits.at(p.param);
  const auto steps = static_cast<long>(std::ceil(p.period * kStepsPerUnit));
  const double dt = p.period / static_cast<double>(steps);
  const StateOnly<Flow> system{flow};
  U u = p.state, slowestAt = u, f, next;
  double slowest = INFINITY;
  for (long k = 0; k < steps; ++k) {
    system.derivative(u, f);
    if (f.norm() < slowest) slowest = f.norm(), slowestAt = u;
    integrate::rk4Step(system, u, f, dt, next);
    u = next;
  }
  U e = slowestAt;
  for (int k = 0; k < 40 && flow.derivative(e).norm() > 1e-12; ++k) {
    U step = flow.jacobian(e).partialPivLu().solve(flow.derivative(e));
    if (!step.allFinite()) return false;
    if (step.norm() > 0.25 * kSaddleReach) step *= 0.25 * kSaddleReach / step.norm();
    e -= step;
    if ((e - slowestAt).norm() > kSaddleReach) return false;
  }
  if (!(flow.derivative(e).norm() <= 1e-10)) return false;
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<J>(flow.jacobian(e)).eigenvalues();
  return lambda.real().maxCoeff() > 0.0 && lambda.real().minCoeff() < 0.0;
}

// A special point of a branch of cycles in two parameters: Z = (u0, T, p, q),
// the equations of the orbit and a test function that is 0 on the line:
// for a fold of cycles det d(phi_T - u0, phase)/d(u0, T), singular where the
// branch turns; for a period doubling mu + 1, mu the real multiplier nearest
// -1; for a torus |mu|^2 - 1, mu the complex one nearest the unit circle;
// for a branch point of a mirror-symmetric orbit lambda + 1, lambda the real
// multiplier of the half map nearest -1, the orbit's equations the half
// map's (Orbits::setMirror).
template <class Flow>
class OrbitLineSystem {
 public:
  static constexpr int kD = Flow::kDim;
  static constexpr int kN = kD + 2;  // the orbit's unknowns (u0, T, p)
  static constexpr int kL = kN + 1;  // and q
  using Z = arclength::Vector<kL>;
  using U = typename Flow::U;

  OrbitLineSystem(const model::Parameters& base, const model::ParameterInfo& p,
                  const model::ParameterInfo& q, OrbitSpecialType type)
      : base_(base), q_(q), type_(type), orbits_(base, p) {}

  Orbits<Flow> orbitsAt(double qValue) const {
    model::Parameters m = base_;
    q_.of(m) = qValue;
    return orbits_.withBase(m);
  }
  // The phase condition's anchor: the last accepted point's orbit.
  void accept(const Z& z) {
    const U u0 = z.template head<kD>();
    orbits_.anchorAt(u0, orbitsAt(z[kN]).at(z[kD + 1]).derivative(u0));
    gradient_.reset();
    period_ = z[kD];
  }
  // The turns the angles make, from the first point's orbit.
  void windAt(const Z& z) { orbits_.windAt(z.template head<kN>()); }
  // A branch point of cycles is followed on the half-period map of the
  // mirror the orbit keeps (Orbits::setMirror), where it is regular.
  // Of two it keeps, the one whose half map has a multiplier nearer -1 (the
  // symmetry the branch point breaks).
  void mirrorAt(const Z& z) {
    const auto mirrors = mirrorsOf(orbitsAt(z[kN]), U(z.template head<kD>()), z[kD], z[kD + 1]);
    if (mirrors.empty()) {
      throw std::invalid_argument(
          "a branch point of cycles is followed on an orbit that is its own mirror image half a "
          "period on (the symmetry the crossing branch breaks); this one is not");
    }
    std::size_t best = 0;
    double nearest = INFINITY;
    for (std::size_t k = 0; k < mirrors.size(); ++k) {
      orbits_.setMirror(mirrors[k]);
      const double miss = std::abs(test(z));
      if (miss < nearest) best = k, nearest = miss;
    }
    orbits_.setMirror(mirrors[best]);
  }

  double test(const Z& z) const {
    const Orbits<Flow> o = orbitsAt(z[kN]);
    if (type_ == OrbitSpecialType::kFoldOfCycles) {
      const auto l = o(z.template head<kN>());
      return l ? l->jacobian.template leftCols<kD + 1>().determinant() : NAN;
    }
    // A branch point: the half map's period doubling (Orbits::setMirror).
    const auto s = o.shootMap(z.template head<kD>(), z[kD], z[kD + 1]);
    if (!s) return NAN;
    OrbitPoint p;
    splitMultipliers(s->monodromy, p);
    double best = NAN;
    for (int i = 0; i < p.multipliers.size(); ++i) {
      const std::complex<double> mu = p.multipliers[i];
      const double g =
          type_ == OrbitSpecialType::kPeriodDoubling || type_ == OrbitSpecialType::kBranchPoint
              ? (std::abs(mu.imag()) < 1e-9 ? mu.real() + 1.0 : NAN)
              : (std::abs(mu.imag()) > 1e-9 ? std::norm(mu) - 1.0 : NAN);
      if (std::isfinite(g) && !(std::abs(g) >= std::abs(best))) best = g;
    }
    return best;
  }

  std::optional<arclength::Linearisation<kL>> operator()(const Z& z) const {
    // Newton's iterates stay within half the last point's period of it: one
    // that wanders off to long periods (from a start that is no special
    // point) would make each shooting seconds long before it failed.
    if (!(std::abs(z[kD] - period_) <= kPeriodTrust * period_)) return std::nullopt;
    const auto l = orbitsAt(z[kN])(z.template head<kN>());
    if (!l) return std::nullopt;
    arclength::Linearisation<kL> out;
    out.residual.template head<kD + 1>() = l->residual;
    out.residual[kD + 1] = test(z);
    if (!out.residual.allFinite()) return std::nullopt;
    out.jacobian.setZero();
    out.jacobian.template topLeftCorner<kD + 1, kN>() = l->jacobian;
    // d/dq of the orbit's equations: phi_T is not linear in q, so a small step.
    const double h = 1e-6 * (1.0 + std::abs(z[kN]));
    const auto up = orbitsAt(z[kN] + h)(z.template head<kN>());
    const auto down = orbitsAt(z[kN] - h)(z.template head<kN>());
    if (!up || !down) return std::nullopt;
    out.jacobian.col(kN).template head<kD + 1>() = (up->residual - down->residual) / (2.0 * h);
    if (!gradient_) {
      gradient_ = two_parameter::gradient<kL>([&](const Z& y) { return test(y); }, z);
    }
    out.jacobian.row(kD + 1) = *gradient_;
    if (!out.jacobian.allFinite()) return std::nullopt;
    return out;
  }

 private:
  model::Parameters base_;
  const model::ParameterInfo& q_;
  OrbitSpecialType type_;
  Orbits<Flow> orbits_;
  // The test function's row of the Jacobian, taken once a correction (at its
  // first iterate after each accepted point) and kept for its other
  // iterations: a chord step in that row, 14 shootings a point instead of 14
  // an iteration. The residual, computed afresh, still decides convergence.
  mutable std::optional<Eigen::Matrix<double, 1, kL>> gradient_;
  double period_ = 0.0;  // the last accepted point's
  static constexpr double kPeriodTrust = 0.5;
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
    case OrbitSpecialType::kBranchPoint:
      return "branch-point";
  }
  return "?";
}

namespace {

template <class Flow>
OrbitGuess nearHopf(const model::Parameters& base, const model::ParameterInfo& parameter,
                    const typename Flow::U& hopfState, double hopfValue, double amplitude) {
  constexpr int kD = Flow::kDim, kN = kD + 2;
  using Y = arclength::Vector<kN>;
  using U = typename Flow::U;
  model::Parameters at = base;
  parameter.of(at) = hopfValue;
  const Eigen::EigenSolver<typename Flow::J> eigen(Flow(at).jacobian(hopfState));
  // The pair nearest the imaginary axis, taken with Im > 0.
  int pair = -1;
  for (int i = 0; i < kD; ++i) {
    const std::complex<double> mu = eigen.eigenvalues()[i];
    if (mu.imag() > 1e-9 &&
        (pair < 0 || std::abs(mu.real()) < std::abs(eigen.eigenvalues()[pair].real()))) {
      pair = i;
    }
  }
  if (pair < 0) throw std::invalid_argument("the point has no complex pair of eigenvalues");
  const double omega = eigen.eigenvalues()[pair].imag();
  Eigen::Matrix<std::complex<double>, kD, 1> q = eigen.eigenvectors().col(pair);
  // Turn q's phase so that Re q . Im q = 0: then Re q and Im q are the axes
  // of the small ellipse the orbit is near the Hopf point.
  const double a = q.real().squaredNorm() - q.imag().squaredNorm();
  const double b = 2.0 * q.real().dot(q.imag());
  q *= std::polar(1.0, -0.5 * std::atan2(b, a));
  const U axis = q.real().normalized();

  Orbits<Flow> orbits(at, parameter);
  Y x;
  x << hopfState + amplitude * axis, 2.0 * M_PI / omega, hopfValue;
  orbits.anchorAt(x);
  Y normal = Y::Zero();
  normal.template head<kD>() = axis;
  const auto found = arclength::correct<kN>(orbits, x, normal, x, 1e-12, 2 * kNewtonIterations);
  if (!found) throw std::invalid_argument("shooting finds no orbit near the Hopf point");
  return {.param = (*found)[kD + 1], .state = found->template head<kD>(), .period = (*found)[kD]};
}

// The shooting equations at a stored orbit x = (u0, T, p) of an earlier
// run, anchored and wound there: where a new branch starts from it.
template <class Flow>
Orbits<Flow> storedOrbits(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const arclength::Vector<Flow::kDim + 2>& x) {
  model::Parameters at = base;
  parameter.of(at) = x[Flow::kDim + 1];
  Orbits<Flow> orbits(at, parameter);
  orbits.anchorAt(x);
  orbits.windAt(x);
  return orbits;
}

template <class Flow>
OrbitGuess nearPeriodDoubling(const model::Parameters& base, const model::ParameterInfo& parameter,
                              const typename Flow::U& state, double period, double value,
                              double amplitude) {
  constexpr int kD = Flow::kDim, kN = kD + 2;
  using Y = arclength::Vector<kN>;
  using U = typename Flow::U;
  Y x;
  x << state, period, value;
  Orbits<Flow> orbits = storedOrbits<Flow>(base, parameter, x);
  // The stored orbit, to the file's digits, converged again at its value.
  Y fixed = Y::Zero();
  fixed[kD + 1] = 1.0;
  const auto orbit = arclength::correct<kN>(orbits, x, fixed, x, 1e-12, 2 * kNewtonIterations);
  if (!orbit) throw std::invalid_argument("shooting finds no orbit at the point");
  const auto shot = orbits.shoot(orbit->template head<kD>(), (*orbit)[kD], value);
  if (!shot) throw std::invalid_argument("the orbit blows up");
  const Eigen::EigenSolver<typename Flow::J> eigen(shot->monodromy);
  int flip = 0;
  for (int i = 1; i < kD; ++i) {
    if (std::abs(eigen.eigenvalues()[i] + 1.0) < std::abs(eigen.eigenvalues()[flip] + 1.0))
      flip = i;
  }
  if (std::abs(eigen.eigenvalues()[flip] + 1.0) > 1e-3)
    throw std::invalid_argument("the orbit has no multiplier near -1");
  const U w = eigen.eigenvectors().col(flip).real().normalized();
  // The orbit that doubles, run twice (or a lower orbit of a cascade run
  // 2^k times), solves the same equations, and shooting may slide along its
  // branch onto it: where the doubled orbit's parameter range is narrower
  // than the offset reaches (the later doublings of a cascade), the first
  // offset lands beyond it. The doubled orbit is the one that, half its
  // period on, is on the other side of the old (near u0 - offset w, about
  // 2 offset away), not back at its start; failing that, a tenth of the
  // offset, twice.
  double offset = amplitude;
  bool lower = false;  // an orbit that closed in half its period was found
  for (int attempt = 0; attempt < 3; ++attempt, offset *= 0.1) {
    x << orbit->template head<kD>() + offset * w, 2.0 * (*orbit)[kD], value;
    orbits.anchorAt(x);
    // Twice the turns over twice the period.
    orbits.windAt(x);
    Y normal = Y::Zero();
    normal.template head<kD>() = w;
    const auto found = arclength::correct<kN>(orbits, x, normal, x, 1e-12, 2 * kNewtonIterations);
    if (!found) continue;
    const U u = found->template head<kD>();
    const auto half = orbits.shoot(u, 0.5 * (*found)[kD], (*found)[kD + 1]);
    if (!half) continue;
    if (!((half->end - u).norm() > offset)) {
      lower = true;
      continue;
    }
    return {.param = (*found)[kD + 1], .state = u, .period = (*found)[kD]};
  }
  throw std::invalid_argument(lower ? "shooting finds only a lower orbit run again near the point "
                                      "(back at its start half its period on), not the doubled one"
                                    : "shooting finds no doubled orbit near the point");
}

// The other branch at a branch point of cycles of a mirror-symmetric orbit:
// the orbit converged again on its mirror's half map (regular there, where
// the full period's equations are singular), w the unit eigenvector of the
// half map's multiplier nearest -1 (the direction that breaks the
// symmetry), the guess u0 + amplitude w with the same period, converged by
// full-period shooting with the parameter free and w . (u0' - u0) =
// amplitude held (as nearPeriodDoubling does for the doubled orbit).
template <class Flow>
OrbitGuess nearCycleBranchPoint(const model::Parameters& base,
                                const model::ParameterInfo& parameter,
                                const typename Flow::U& state, double period, double value,
                                double amplitude) {
  constexpr int kD = Flow::kDim, kN = kD + 2;
  using Y = arclength::Vector<kN>;
  using U = typename Flow::U;
  Y x;
  x << state, period, value;
  Orbits<Flow> orbits = storedOrbits<Flow>(base, parameter, x);
  // An orbit of these equations at all, to the stored digits (the scene may
  // give other numbers than the run that found it).
  const auto closes = orbits.shoot(state, period, value);
  if (!closes || !((closes->end - state).norm() <= 1e-6 * (1.0 + state.norm()))) {
    throw std::invalid_argument("shooting finds no orbit at the point");
  }
  const std::vector<typename Flow::J> mirrors = mirrorsOf(orbits, state, period, value);
  if (mirrors.empty()) {
    throw std::invalid_argument(
        "the orbit at the point is not its own mirror image half a period on (a branch is "
        "started at a branch point of a mirror-symmetric orbit)");
  }
  Y fixed = Y::Zero();
  fixed[kD + 1] = 1.0;
  // Of the mirrors the orbit keeps, the one whose half map has a multiplier
  // nearest -1: the symmetry the point breaks.
  double nearest = INFINITY;
  U w = U::Zero();
  Y orbit = x;
  for (const typename Flow::J& sigma : mirrors) {
    Orbits<Flow> half = orbits;
    half.setMirror(sigma);
    const auto converged = arclength::correct<kN>(half, x, fixed, x, 1e-12, 2 * kNewtonIterations);
    if (!converged) continue;
    const auto shot = half.shootMap(converged->template head<kD>(), (*converged)[kD], value);
    if (!shot) continue;
    const Eigen::EigenSolver<typename Flow::J> eigen(shot->monodromy);
    for (int i = 0; i < kD; ++i) {
      const std::complex<double> lambda = eigen.eigenvalues()[i];
      if (std::abs(lambda.imag()) > 1e-9 || !(std::abs(lambda + 1.0) < nearest)) continue;
      nearest = std::abs(lambda + 1.0);
      w = eigen.eigenvectors().col(i).real().normalized();
      orbit = *converged;
    }
  }
  if (!(nearest <= 1e-3)) {
    throw std::invalid_argument("the orbit's half-period map has no multiplier near -1");
  }
  x << orbit.template head<kD>() + amplitude * w, orbit[kD], value;
  orbits.anchorAt(x);
  Y normal = Y::Zero();
  normal.template head<kD>() = w;
  const auto found = arclength::correct<kN>(orbits, x, normal, x, 1e-12, 2 * kNewtonIterations);
  if (!found) throw std::invalid_argument("shooting finds no orbit of the other branch");
  // Held offset or not, Newton's method may land on the symmetric branch
  // again (its tangent is not normal to w).
  if (!mirrorsOf(orbits, U(found->template head<kD>()), (*found)[kD], (*found)[kD + 1]).empty()) {
    throw std::invalid_argument("shooting finds the symmetric orbit again, not the other branch");
  }
  return {.param = (*found)[kD + 1], .state = found->template head<kD>(), .period = (*found)[kD]};
}

template <class Flow>
OrbitBranch continueBranch(const model::Parameters& base, const model::ParameterInfo& parameter,
                           const typename Flow::U& start, double period,
                           const ContinuationSettings& settings) {
  constexpr int kD = Flow::kDim, kN = kD + 2;
  using Y = arclength::Vector<kN>;
  Orbits<Flow> orbits(base, parameter);
  const double from = parameter.of(base);
  Y x;
  x << start, period, from;
  orbits.anchorAt(x);
  orbits.windAt(x);
  // The orbit itself, at the scene's value of the parameter.
  Y fixed = Y::Zero();
  fixed[kD + 1] = 1.0;
  const auto first =
      arclength::correct<kN>(orbits, x, fixed, x, settings.tolerance, kNewtonIterations);
  if (!first) throw std::invalid_argument("shooting finds no periodic orbit near the start");
  x = *first;
  // A mirror-symmetric orbit (the zigzags) is followed on its half map
  // (Orbits::setMirror): there the symmetric branch is regular at the
  // pitchfork of cycles that breaks the mirror, where the full period's
  // equations are singular. On them the corrector near the pitchfork could
  // land on the other branch, and did: gravity's zigzag-2 at gamma = 3,
  // kappa = 0.2, followed from some starts, turned back at g = 1.5032 onto
  // the asymmetric orbits, reported as a fold of cycles. The branch point is
  // then a half map's multiplier through -1 (branchPointTest).
  std::vector<typename Flow::J> mirrors;
  if constexpr (requires { Flow::kMirrors; }) {
    mirrors = mirrorsOf(orbits, typename Flow::U(x.template head<kD>()), x[kD], x[kD + 1]);
  }
  // One mirror only: of an orbit that keeps two, a pitchfork that keeps the
  // first and breaks the other is a branch point of the first's half map
  // too, singular there as the full period's equations are, and its
  // multiplier there is +1, where branchPointTest does not vanish.
  if (mirrors.size() > 1) mirrors.clear();
  if (!mirrors.empty()) {
    orbits.setMirror(mirrors.front());
    const auto half =
        arclength::correct<kN>(orbits, x, fixed, x, settings.tolerance, kNewtonIterations);
    if (!half) throw std::invalid_argument("shooting finds no periodic orbit near the start");
    x = *half;
  }
  orbits.anchorAt(x);
  Y direction = Y::Zero();
  direction[kD + 1] = settings.to >= from ? 1.0 : -1.0;
  const arclength::Jacobian<kN> firstJacobian = orbits(x)->jacobian;
  Y t = arclength::tangent<kN>(firstJacobian, direction);

  OrbitBranch branch;
  branch.points.push_back(pointAt(orbits, x));
  const double firstPeriod = x[kD];
  double step = settings.step;
  int stalled = 0;  // points in a row taken at steps below kStallFraction of the largest
  // A branch point's test: the bordered Jacobian's determinant, or on the
  // mirror's half map H = sigma D phi_{T/2} the product of (lambda + 1)
  // over its nontrivial multipliers.
  auto branchPointTest = [&](const arclength::Jacobian<kN>& jacobian, const Y& tangent) {
    if (mirrors.empty()) return arclength::bordered<kN>(jacobian, tangent).determinant();
    using J = typename Flow::J;
    OrbitPoint q;
    splitMultipliers(J(jacobian.template block<kD, kD>(0, 0) + J::Identity()), q);
    return periodDoublingTest(q.multipliers);
  };
  auto tests = [&](const OrbitPoint& p, const Y& tangent, const arclength::Jacobian<kN>& jacobian) {
    return std::array<double, 4>{tangent[kD + 1], periodDoublingTest(p.multipliers),
                                 torusTest(p.multipliers), branchPointTest(jacobian, tangent)};
  };
  std::array<double, 4> before = tests(branch.points.back(), t, firstJacobian);
  auto endAtHomoclinic = [&](const OrbitPoint& last) {
    // A homoclinic orbit lingers at its saddle, where the flow stops; an
    // orbit whose period rises steeply without one near is something else
    // (the reduced equations' circular-drift at kappa = 0.2, gamma = 3,
    // where the slaved speed's root is about to vanish on the way round).
    if (!passesASaddle(orbits, last)) {
      branch.stop = "no progress beyond " + describeValue(parameter, last.param) +
                    ": the period rose steeply, to " + util::roughNumberText(last.period) +
                    ", with no saddle near the orbit: not a homoclinic orbit";
      return;
    }
    OrbitSpecialPoint s{
        .type = OrbitSpecialType::kHomoclinic, .at = last, .after = branch.points.size() - 1};
    s.at.param = homoclinicEnd(branch.points);
    branch.special.push_back(s);
    branch.stop = "the period grew to " + std::to_string(last.period) +
                  ": a homoclinic orbit ends the branch at " + describeValue(parameter, s.at.param);
  };
  while (static_cast<int>(branch.points.size()) < settings.maxPoints) {
    util::throwIfStopped();
    const Y predicted = x + step * t;
    int iterations = 0;
    const auto next = arclength::correct<kN>(orbits, predicted, t, predicted, settings.tolerance,
                                             kNewtonIterations, &iterations);
    if (!next || (*next - x).norm() > 2.0 * step) {
      step *= 0.5;
      if (step < settings.minStep) {
        // The period still rising with the parameter all but fixed: the
        // homoclinic orbit is nearer than double precision lets the branch
        // go (the reduced equations' saddle is weak, lambda ~ 1, and the
        // period there grows only some 20 by p_h - p = 1e-14).
        if (std::abs(t[kD + 1]) < kHomoclinicSlope && t[kD] > 0.5 && branch.points.size() >= 6) {
          endAtHomoclinic(branch.points.back());
        } else {
          branch.stop = "no convergence beyond " + describeValue(parameter, x[kD + 1]);
        }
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
    const std::array<double, 4> after = tests(point, tNext, l->jacobian);
    const OrbitSpecialType types[] = {OrbitSpecialType::kFoldOfCycles,
                                      OrbitSpecialType::kPeriodDoubling, OrbitSpecialType::kTorus,
                                      OrbitSpecialType::kBranchPoint};
    for (int k = 0; k < 4; ++k) {
      if ((before[k] < 0.0) == (after[k] < 0.0)) continue;
      // The bordered determinant holds the phase condition's row, whose
      // anchor moved on to x after `before` was taken: near a branch point
      // the move alone can flip its sign. Taken again under this anchor, as
      // `after` and locate's trials are, or the change is no crossing.
      if (k == 3 && mirrors.empty()) {
        const auto here = orbits(x);
        if (!here ||
            (arclength::bordered<kN>(here->jacobian, t).determinant() < 0.0) == (after[3] < 0.0))
          continue;
      }
      auto test = [&](const Y& at, const Y& tangent) {
        if (k == 0) return tangent[kD + 1];
        if (k == 3) {
          const auto lAt = orbits(at);
          return lAt ? branchPointTest(lAt->jacobian, tangent) : NAN;
        }
        OrbitPoint q;
        if (const auto s = orbits.shoot(at.template head<kD>(), at[kD], at[kD + 1]))
          splitMultipliers(s->monodromy, q);
        return k == 1 ? periodDoublingTest(q.multipliers) : torusTest(q.multipliers);
      };
      const auto found =
          arclength::locate<kN>(orbits, x, t, step, test, settings.tolerance, kNewtonIterations);
      if (!found) continue;
      OrbitSpecialPoint s{
          .type = types[k], .at = pointAt(orbits, *found), .after = branch.points.size() - 1};
      if (types[k] == OrbitSpecialType::kTorus && !complexPairOnCircle(s.at.multipliers)) continue;
      branch.special.push_back(s);
      if (toString(types[k]) == settings.stopAt) {
        branch.points.push_back(s.at);
        branch.stop = "stopped at the first " + std::string(settings.stopAt) + " point";
        return branch;
      }
    }
    // The half map's Newton converges far past where the full period's
    // stalls (its Jacobian's condition is the square root), into orbits
    // whose other multipliers single shooting's monodromy cannot resolve
    // (1e-16 of the largest): gravity's zigzag-2 followed down from g = 1
    // reached |mu| 3e15 in 1,700 orbits, three minutes, with 378 "period
    // doublings" of noise on the way. Such a branch ends before its
    // largest multiplier passes kLargestMultiplier (the special points
    // before it kept).
    if (!mirrors.empty() && point.largestMultiplier() > kLargestMultiplier) {
      branch.stop = "stopped at " + describeValue(parameter, x[kD + 1]) +
                    ": beyond it the largest multiplier passes " +
                    util::roughNumberText(kLargestMultiplier);
      return branch;
    }
    if ((x[kD + 1] - settings.to) * ((*next)[kD + 1] - settings.to) <= 0.0) {
      // On the chord; failing that, from the later point with p alone moved.
      auto endFrom = [&](const Y& guess) {
        return arclength::correct<kN>(orbits, guess, fixed, guess, settings.tolerance,
                                      kNewtonIterations);
      };
      Y moved = *next;
      moved[kD + 1] = settings.to;
      auto end = endFrom(arclength::chordAt<kN>(x, *next, kD + 1, settings.to));
      if (!end) end = endFrom(moved);
      if (end) branch.points.push_back(pointAt(orbits, *end));
      branch.stop = "reached " + describeValue(parameter, settings.to);
      return branch;
    }
    x = *next;
    t = tNext;
    before = after;
    orbits.anchorAt(x);
    branch.points.push_back(point);
    if (x[kD] > kHomoclinicGrowth * firstPeriod) {
      endAtHomoclinic(point);
      return branch;
    }
    // Where |mu| grows past 1e5 the shooting's Newton converges only at
    // steps that never grow again: the zigzag-2 ends of Figs 4 and 9(b)
    // crawled 3,000 points over 8e-4 in g, most of those scans' minutes.
    // Stop there and say so (or name the homoclinic end it may be).
    stalled = step < two_parameter::kStallFraction * settings.maxStep ? stalled + 1 : 0;
    if (stalled == two_parameter::kStalledPoints) {
      if (std::abs(t[kD + 1]) < kHomoclinicSlope && t[kD] > 0.5) {
        endAtHomoclinic(point);
      } else {
        branch.stop = "no progress beyond " + describeValue(parameter, x[kD + 1]) +
                      " (its steps fell below " +
                      util::roughNumberText(two_parameter::kStallFraction * settings.maxStep) +
                      ", the largest multiplier " +
                      util::roughNumberText(point.largestMultiplier()) + ")";
      }
      return branch;
    }
    if (!parameter.range.contains(x[kD + 1])) {
      branch.stop = "left the range of " + std::string(parameter.key);
      return branch;
    }
    step = std::min({iterations <= 3   ? 1.3 * step
                     : iterations >= 6 ? 0.7 * step
                                       : step,
                     settings.maxStep});
  }
  branch.stop = "stopped after " + std::to_string(settings.maxPoints) + " points";
  return branch;
}

template <class Flow>
SpecialLine followOrbitLine(const model::Parameters& base, const model::ParameterInfo& parameter,
                            const model::ParameterInfo& param2, OrbitSpecialType type,
                            const typename Flow::U& state, double period, double value,
                            const ContinuationSettings& settings) {
  using System = OrbitLineSystem<Flow>;
  constexpr int kD = Flow::kDim, kL = System::kL;
  if (type == OrbitSpecialType::kHomoclinic)
    throw std::invalid_argument("a homoclinic end is not followed in two parameters");
  System system(base, parameter, param2, type);
  typename System::Z z;
  z << state, period, value, param2.of(base);
  system.windAt(z);
  // The orbit's equations are singular at a branch point; its mirror's half
  // map's are not.
  if (type == OrbitSpecialType::kBranchPoint) system.mirrorAt(z);
  system.accept(z);
  const two_parameter::Line<kL> found =
      two_parameter::follow<kL>(system, z, parameter, param2, settings, kNewtonIterations,
                                [&](const typename System::Z& x) { system.accept(x); });
  SpecialLine line{.name = std::string(toString(type)), .points = {}, .stop = found.stop};
  for (const auto& x : found.points) {
    line.points.push_back(
        {.param = x[kD + 1], .param2 = x[kD + 2], .state = x.template head<kD>(), .period = x[kD]});
  }
  return line;
}

}  // namespace

OrbitGuess orbitNearHopf(const model::Parameters& base, const model::ParameterInfo& parameter,
                         const model::FullModel::Core& hopfState, double hopfValue,
                         double amplitude) {
  return nearHopf<flows::Full>(base, parameter, hopfState, hopfValue, amplitude);
}

OrbitGuess orbitNearPeriodDoubling(const model::Parameters& base,
                                   const model::ParameterInfo& parameter,
                                   const model::FullModel::Core& state, double period, double value,
                                   double amplitude) {
  return nearPeriodDoubling<flows::Full>(base, parameter, state, period, value, amplitude);
}

OrbitGuess orbitNearCycleBranchPoint(const model::Parameters& base,
                                     const model::ParameterInfo& parameter,
                                     const model::FullModel::Core& state, double period,
                                     double value, double amplitude) {
  return nearCycleBranchPoint<flows::Full>(base, parameter, state, period, value, amplitude);
}

OrbitBranch continueOrbit(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const model::FullModel::Core& start, double period,
                          const ContinuationSettings& settings) {
  return continueBranch<flows::Full>(base, parameter, start, period, settings);
}

SpecialLine continueOrbitSpecialLine(const model::Parameters& base,
                                     const model::ParameterInfo& parameter,
                                     const model::ParameterInfo& param2, OrbitSpecialType type,
                                     const model::FullModel::Core& state, double period,
                                     double value, const ContinuationSettings& settings) {
  return followOrbitLine<flows::Full>(base, parameter, param2, type, state, period, value,
                                      settings);
}

OrbitGuess reducedOrbitNearHopf(const model::Parameters& base,
                                const model::ParameterInfo& parameter,
                                const Eigen::Vector2d& hopfState, double hopfValue,
                                double amplitude) {
  return nearHopf<flows::Reduced>(base, parameter, hopfState, hopfValue, amplitude);
}

OrbitBranch continueReducedOrbit(const model::Parameters& base,
                                 const model::ParameterInfo& parameter,
                                 const Eigen::Vector2d& start, double period,
                                 const ContinuationSettings& settings) {
  return continueBranch<flows::Reduced>(base, parameter, start, period, settings);
}

}  // namespace spp::analysis
