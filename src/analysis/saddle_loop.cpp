#include "analysis/saddle_loop.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/phase_fixed_points.h"
#include "integrate/rk4.h"
#include "model/angles.h"

namespace spp::analysis {
namespace {

using Eigen::Vector2d;

// RK4 at a fixed step. The zero, where the split changes by 1.5e3 a unit
// of g (gamma = 3, kappa = 0.75), moved by 1e-12 between steps 0.01 and
// 0.02 and by at most 4.3e-11 between 0.02 and 0.05 (kappa = 0.75, gamma =
// 1.7, 2.5 and 3): well inside the lines' 1e-10.
constexpr double kStep = 0.05;
// Distances along the manifolds' eigenvectors where their integrations
// start: the linear manifold's error, ~ their square. Starts ten times
// nearer moved the zero by at most 3.5e-12 (the same three points). The
// stable one's is wide because that manifold is slow (its eigenvalue -0.13
// at gamma = 3, kappa = 0.75) and integrated backwards.
constexpr double kUnstableStart = 1e-6;
constexpr double kStableStart = 1e-3;
// Longer than either passage takes on the papers' planes (under 100).
constexpr double kLongest = 400.0;
// A manifold that passes keeps phi moving the winding way on the papers'
// planes; one whose phi falls back this far is swinging back into a
// zigzag-1, whose swing may never reach the section. (Chosen, not tuned: a
// passing manifold taken for one turning back gives a sign without a zero,
// which kJump refuses.)
constexpr double kFallBack = 0.2;
// The split where the unstable manifold turns back before the section.
constexpr double kTurnedBackSplit = 1.0;
// The split's largest at the ends of a zero's last bracket.
constexpr double kJump = 1e-3;

// The reduced flow as integrate::rk4Step takes it.
struct PhaseFlow {
  using State = Vector2d;
  const model::ReducedModel& model;
  void derivative(const State& y, State& d) const { d = model.flow(y[0], y[1]); }
};

// Where an integration towards a section ends.
struct Passage {
  enum { kCrossed, kTurnedBack, kFailed } end = kFailed;
  double psi = 0.0;  // where it crossed
};

// Integrates from x (backwards for dt < 0) until phi crosses `section`.
Passage toSection(const model::ReducedModel& m, Vector2d x, double dt, double section) {
  const PhaseFlow flow{m};
  const double towards = section > x[0] ? 1.0 : -1.0;
  double farthest = x[0];
  Vector2d f, next;
  for (double t = 0.0; t < kLongest; t += std::abs(dt)) {
    flow.derivative(x, f);
    integrate::rk4Step(flow, x, f, dt, next);
    if (!next.allFinite()) return {};
    if ((next[0] - section) * (x[0] - section) <= 0.0) {
      const double s = (section - x[0]) / (next[0] - x[0]);
      return {Passage::kCrossed, x[1] + s * (next[1] - x[1])};
    }
    // Turned back: phi fell back kFallBack from the farthest it reached.
    farthest = towards > 0.0 ? std::max(farthest, next[0]) : std::min(farthest, next[0]);
    if (towards * (farthest - next[0]) > kFallBack) return {Passage::kTurnedBack};
    x = next;
  }
  return {};
}

// pi where the flow repeats when phi gains pi (the electric-like force
// couples to 2 theta), else 2 pi.
double turnOf(const model::ReducedModel& m) {
  for (const Vector2d& u : {Vector2d(0.3, 0.7), Vector2d(1.1, 2.3), Vector2d(2.9, 0.2)}) {
    const Vector2d f = m.flow(u[0], u[1]), g = m.flow(u[0] + model::kPi, u[1]);
    if (!((f - g).norm() <= 1e-12 * (1.0 + f.norm()))) return model::kTwoPi;
  }
  return model::kPi;
}

}  // namespace

std::optional<double> saddleLoopSplit(const model::ReducedModel& m, SaddleLoop& loop) {
  const std::optional<Vector2d> saddle = refinePhaseFixedPoint(m, loop.saddle);
  if (!saddle) return std::nullopt;
  loop.saddle = *saddle;
  const Eigen::EigenSolver<Eigen::Matrix2d> es(stabilityMatrix(m, (*saddle)[0], (*saddle)[1]));
  const Eigen::Vector2cd lambda = es.eigenvalues();
  if (lambda.imag().cwiseAbs().maxCoeff() > 0.0) return std::nullopt;
  const int u = lambda[0].real() > 0.0 ? 0 : 1;
  if (!(lambda[u].real() > 0.0 && lambda[1 - u].real() < 0.0)) return std::nullopt;
  const double w = loop.winding;
  Vector2d unstable = es.eigenvectors().col(u).real().normalized();
  Vector2d stable = es.eigenvectors().col(1 - u).real().normalized();
  // The unstable branch that leaves in the winding sense; the stable branch
  // that arrives from behind (in the image's frame: the saddle's own,
  // left backwards against the winding sense).
  if (unstable[0] * w < 0.0) unstable = -unstable;
  if (stable[0] * w > 0.0) stable = -stable;
  const double turn = turnOf(m);
  const double sectionOffset = w * kSectionOffset;
  const Passage arriving =
      toSection(m, *saddle + kStableStart * stable, -kStep, (*saddle)[0] - sectionOffset);
  if (arriving.end != Passage::kCrossed) return std::nullopt;
  const Passage leaving = toSection(m, *saddle + kUnstableStart * unstable, kStep,
                                    (*saddle)[0] + w * turn - sectionOffset);
  if (leaving.end == Passage::kTurnedBack) return kTurnedBackSplit;
  if (leaving.end == Passage::kFailed) return std::nullopt;
  // Which side of the stable manifold passes on: the side the unstable
  // eigenvector (pointing the winding way) lies on, read along the
  // section's direction (0, 1) in the eigenvectors' basis.
  Eigen::Matrix2d basis;
  basis << -stable, unstable;
  const double side = basis.partialPivLu().solve(Vector2d(0.0, 1.0))[1];
  // psi's period is pi: a loop may come back with psi a turn on.
  const double split = std::remainder(leaving.psi - arriving.psi, model::kPi);
  return side > 0.0 ? -split : split;
}

std::optional<double> saddleLoopZero(const model::Parameters& base, double model::Parameters::*y,
                                     double guess, double step, SaddleLoop& loop,
                                     double tolerance) {
  auto split = [&](double value) {
    model::Parameters p = base;
    p.*y = value;
    return saddleLoopSplit(model::ReducedModel(p), loop);
  };
  // The bracket: from the guess towards the zero (up while the unstable
  // manifold passes), in steps doubling.
  std::optional<double> f = split(guess);
  if (!f) return std::nullopt;
  if (*f == 0.0) return guess;
  const double towards = *f < 0.0 ? 1.0 : -1.0;
  double a = guess, fa = *f, b = guess, fb = *f;
  for (int k = 0; k < kBracketSteps && (fb < 0.0) == (fa < 0.0); ++k) {
    a = b;
    fa = fb;
    b = guess + towards * step * static_cast<double>((2 << k) - 1);
    f = split(b);
    if (!f) return std::nullopt;
    fb = *f;
  }
  if ((fb < 0.0) == (fa < 0.0)) return std::nullopt;
  // The ends' values as the split gave them (the Illinois step halves fa).
  double splitA = fa, splitB = fb;
  for (int k = 0; k < 100 && std::abs(b - a) > tolerance; ++k) {
    double c = b - fb * (b - a) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) c = 0.5 * (a + b);
    const std::optional<double> fc = split(c);
    if (!fc) return std::nullopt;
    if (*fc == 0.0) return c;
    if ((*fc < 0.0) != (fb < 0.0)) {
      a = b;
      fa = fb;
      splitA = splitB;
    } else {
      fa *= 0.5;  // the same end kept again: the Illinois step
    }
    b = c;
    fb = splitB = *fc;
  }
  // A zero, not a jump: the split small at both ends of the last bracket
  // (it changes by 1.5e3 a unit of g at gamma = 3, kappa = 0.75, so 1e-7
  // at 1e-10 from the zero), not the turned-back stand-in at one of them
  // (a manifold that turns back on one side and passes far off on the
  // other, with no loop between).
  if (!(std::max(std::abs(splitA), std::abs(splitB)) < kJump)) return std::nullopt;
  return 0.5 * (a + b);
}

}  // namespace spp::analysis
