#include "pipeline/reduced_lines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "analysis/phase_fixed_points.h"
#include "analysis/saddle_loop.h"
#include "analysis/winding_bound.h"
#include "model/angles.h"
#include "model/reduced_model.h"
#include "pipeline/classify_run.h"
#include "simulation/run.h"
#include "util/worker_pool.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Rungs tried in turn while the verdict is unclassified: the short first one
// settles most points cheaply, the longer ones the periods that grow near the
// lines (a flow on a cylinder: unclassified only means "not long enough").
// Each is one run, without classifyRun's doubling: an unsettled verdict names
// a fixed point, which is neither line's motion.
constexpr std::array<simulation::TimeSettings, 5> kTimes{{
    {40.0, 200.0},
    {400.0, 400.0},
    {1500.0, 500.0},
    {6000.0, 2000.0},
    {24000.0, 8000.0},
}};

// Samples every 0.05 rather than classifyRun's 0.01: the reduced orbits of
// the papers' planes have periods of 9 and more (omega <= 0.7), so an
// extreme sampled every 0.05 is off by (omega dt)^2 / 8 < 2e-4 of the orbit,
// below the classifier's 1e-3 return tolerance; sampling is most of a
// reduced run's cost, and every line of Figs 1(a), 1(b) and 6 came out the
// same as at 0.01 (at 0.1 the first rung mostly fails).
constexpr double kSampling = 0.05;

// The classifier names a periodic orbit from four returns to its section (one
// a period for the lines' motions): a window under three periods cannot hold
// them. Such a rung could still name a fixed point the orbit lingers near
// (an unsettled straight), which the ladder would take for a third motion;
// the longer window names the orbit. The lines of Figs 1(a), 1(b) and 6 came
// out byte-identical without those rungs (in Fig 1(a)'s gamma = 0.2 column, where the periods near
// the line reach 250 below it and 540 above, each run there spent 3,040 time units on the first
// three rungs before the fourth named its orbit).
constexpr double kFewestPeriods = 3.0;

// What one run ended in, and the period where it is periodic.
struct Verdict {
  Motion motion = Motion::kUnclassified;
  double period = 0.0;  // 0: none
};

simulation::InitialState reducedState(double phi, double psi) {
  simulation::InitialState init;
  init.phi = phi;
  init.psi = psi;
  return init;
}

// What one run ends in; with belowEnd, the end state where it is `below`.
// `shortest`: a period the orbit is known to have at least (0: none known);
// the rungs whose window cannot hold kFewestPeriods of it are skipped.
Verdict motionFrom(simulation::RunSpec run, Motion below, simulation::InitialState* belowEnd,
                   double shortest = 0.0) {
  Verdict v;
  for (const simulation::TimeSettings& times : kTimes) {
    if (times.duration < kFewestPeriods * shortest && &times != &kTimes.back()) continue;
    run.time = times;
    simulation::InitialState end;
    try {
      const analysis::Classification c =
          classifyRun(run, simulation::endTime(run), &end, {}, kSampling);
      v = {c.motion, c.periodic && c.period ? *c.period : 0.0};
    } catch (const simulation::SimulationFailure&) {
      // The reduction is singular on the way (v = 0 under gravity for
      // gamma <= 0, no speed moving against a large g, s = 0 at h = h*
      // under the electric force): this start gives no motion; the other
      // starts may.
      return {};
    }
    if (v.motion == below && belowEnd) *belowEnd = end;
    if (v.motion != Motion::kUnclassified) return v;
  }
  return v;
}

// A bracket [lo, hi] between neighbouring grid rows, its motions at both ends
// and, where lo is `below`, the state on that attractor at lo.
struct Bracket {
  double lo, hi;
  Motion atLo, atHi;
  std::optional<simulation::InitialState> branch;
  double periodLo = 0.0, periodHi = 0.0;  // of the orbits at lo and hi (0: none)
};

Verdict probeAt(const scene::Sweep& sweep, int i, double y, Motion below, Motion above,
                const simulation::InitialState* from, simulation::InitialState* belowEnd,
                double shortest);

// Bisects a bracket to ytol for a below -> above change; NaN where there is
// none.
//  - below at lo, above at hi: the change itself. A third motion at a
//    midpoint means two changes (below -> it -> above), neither of them
//    below -> above: NaN.
//  - another motion X at lo, above at hi: `below` may hide between them in an
//    interval narrower than the grid's spacing (circular-drift for
//    0 < g < 0.0076 at gamma 1.6, kappa 0.75, above the row g = 0, which is
//    circular). The bracket keeps X (or a third motion) at lo and above at
//    hi, so it always holds such an interval, and a midpoint lands inside
//    once it is narrower than twice the interval; from there, the first case.
//  - below at lo, X at hi: the same for `above` (zigzag-1 for
//    0.0086 < h < 0.025 at gamma 0.8 in Fig 6, above the row h = 0).
// Each midpoint continues the `below` branch from lo (see reducedMotionAt).
// The result is the middle of the last bracket: within ytol / 2 of where the
// classification changes.
double bisect(const scene::Sweep& sweep, int i, Bracket b, Motion below, Motion above,
              double ytol) {
  while (b.hi - b.lo > ytol) {
    const double mid = 0.5 * (b.lo + b.hi);
    if (mid <= b.lo || mid >= b.hi) break;  // no double between them
    simulation::InitialState end;
    // Between an orbit of each line's motion the midpoint's orbit, on one
    // side or the other, is at least as long as the shorter: both periods
    // grow towards the line (the homoclinic orbit's logarithmic law; seen on
    // both sides of both lines).
    const bool bracketed = b.atLo == below && b.atHi == above;
    const double shortest = bracketed ? std::min(b.periodLo, b.periodHi) : 0.0;
    const Verdict v =
        probeAt(sweep, i, mid, below, above, b.branch ? &*b.branch : nullptr, &end, shortest);
    const Motion m = v.motion;
    if (bracketed && m != below && m != above) return kNaN;
    // The midpoint replaces the end it sides with: `below`, and a third
    // motion while above is at hi, go low; `above`, and a third motion while
    // below is at lo, go high.
    const bool low = m == below || (m != above && b.atHi == above && b.atLo != below);
    if (low) {
      b.lo = mid;
      b.atLo = m;
      b.periodLo = v.period;
      if (m == below) b.branch = end;
    } else {
      b.hi = mid;
      b.atHi = m;
      b.periodHi = v.period;
    }
  }
  return b.atLo == below && b.atHi == above ? 0.5 * (b.lo + b.hi) : kNaN;
}

// Whether `below` could be at row value y at all: circular and circular-drift
// wind in phi, which analysis::windingPossible rules out cheaply where it
// cannot be (above g = 0.7 at gamma 3, kappa 0.75, and for gamma <= 0 under
// gravity, where most of a column would otherwise be run for nothing).
bool belowPossible(const scene::Sweep& sweep, int i, double y, Motion below) {
  if (below != Motion::kCircular && below != Motion::kCircularDrift) return true;
  return analysis::windingPossible(model::ReducedModel(reducedRunAt(sweep, i, y).parameters));
}

// The first below -> above change going up column i, or NaN.
double columnPoint(const scene::Sweep& sweep, int i, Motion below, Motion above, double ytol) {
  const scene::SweepAxis& axis = *sweep.y;
  // The rows in increasing y, whichever way the axis runs.
  std::vector<int> rows(static_cast<std::size_t>(axis.steps));
  std::iota(rows.begin(), rows.end(), 0);
  if (axis.to < axis.from) std::reverse(rows.begin(), rows.end());
  Motion previous = Motion::kUnclassified;
  double previousPeriod = 0.0;
  bool previousPossible = false;
  std::optional<simulation::InitialState> branch;  // on `below` at the previous row
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const double y = axis.value(rows[n]);
    const bool possible = belowPossible(sweep, i, y, below);
    // A row is run where `below` could be, or could be just under it (the
    // row that closes a bracket below -> X must be known to bisect it).
    Verdict v;
    simulation::InitialState end;
    if (possible || previousPossible) {
      v = probeAt(sweep, i, y, below, above, branch ? &*branch : nullptr, &end, 0.0);
    }
    const Motion m = v.motion;
    if (n > 0 && m != previous && (previous == below || m == above)) {
      const Bracket b{.lo = axis.value(rows[n - 1]),
                      .hi = y,
                      .atLo = previous,
                      .atHi = m,
                      .branch = branch,
                      .periodLo = previousPeriod,
                      .periodHi = v.period};
      const double found = bisect(sweep, i, b, below, above, ytol);
      if (std::isfinite(found)) return found;
    }
    previous = m;
    previousPeriod = v.period;
    previousPossible = possible;
    branch.reset();
    if (m == below) branch = end;
  }
  return kNaN;
}

}  // namespace

simulation::RunSpec reducedRunAt(const scene::Sweep& sweep, int i, double y) {
  simulation::RunSpec run = sweep.runAt(i, 0, 0);
  run.parameters.*(sweep.y->key.member) = y;
  run.equations = simulation::Equations::kReduced;
  // The sweep's integrator is chosen for the full model (an rk4 step of 1e-4
  // would make a reduced run 2e7 steps); the line's 1e-6 in y needs the
  // orbit right near the saddle, which dopri5 at these tolerances gives (it
  // separates g = 0.245132 from 0.245133 at gamma 3).
  run.integrator = simulation::IntegratorSettings{};
  run.time = kTimes[0];
  return run;
}

const std::vector<simulation::InitialState>& reducedInitialStates() {
  // One start for each sense of rotation (dphi/dt has the sign of
  // -a s sin 2psi), near the free particle's two circular orbits, from which
  // the circular and circular-drift branches continue as the force grows.
  // psi in (pi/4, 3pi/4) keeps s > 0 for b < 0; phi = 0, across the gravity-
  // like force, keeps the start regular for gamma > 0 (against a large g the
  // cubic for v has no positive root). Two, because the second still counts
  // where the first's run fails.
  static const std::vector<simulation::InitialState> states{
      reducedState(0.0, 1.2),
      reducedState(0.0, model::kPi - 1.2),
  };
  return states;
}

Motion reducedMotionAt(const scene::Sweep& sweep, int i, double y, Motion below, Motion above,
                       const simulation::InitialState* from, simulation::InitialState* belowEnd) {
  return probeAt(sweep, i, y, below, above, from, belowEnd, 0.0).motion;
}

namespace {

// reducedMotionAt, with the period of the orbit it names; `shortest`, a
// period the orbit from `from` is known to have at least (motionFrom).
Verdict probeAt(const scene::Sweep& sweep, int i, double y, Motion below, Motion above,
                const simulation::InitialState* from, simulation::InitialState* belowEnd,
                double shortest) {
  simulation::RunSpec run = reducedRunAt(sweep, i, y);
  if (from) {
    // The branch decides where it ends in either: whether `below` still
    // exists here is what following it asks. The fixed starts only speak
    // where its run fails or ends in a third motion.
    run.initial = *from;
    const Verdict v = motionFrom(run, below, belowEnd, shortest);
    if (v.motion == below || v.motion == above) return v;
  }
  Verdict first, seenAbove;
  const std::vector<simulation::InitialState>& starts = reducedInitialStates();
  for (std::size_t n = 0; n < starts.size(); ++n) {
    run.initial = starts[n];
    // From afar, with every rung: the hint is the branch's.
    const Verdict v = motionFrom(run, below, belowEnd);
    if (v.motion == below) return v;  // the rest could only add what is not `below`
    if (v.motion == above && seenAbove.motion != above) seenAbove = v;
    if (n == 0) first = v;
  }
  return seenAbove.motion == above ? seenAbove : first;
}

}  // namespace

namespace {

// The loop's zero is found to this (in y): far below the bisection's ytol.
constexpr double kLoopTolerance = 1e-10;
// How far from a bisected change a loop's zero may lie and be taken for
// it, in bisection tolerances: near g = 0 the bisection misses the loop by
// more than its tolerance (1.25e-6 at gamma = 1.7, kappa = 0.75, where the
// saddle's unstable manifold, integrated alone, stops winding between the
// zero and the bisected point: the orbits there take longer than the
// classifying runs to settle). Under Fig 6's 8.7e-6 between the saddles'
// loop and where the circular orbit ends (circularZigzagLine).
constexpr double kLoopWidth = 4.0;
// Columns a chain takes in turn (reducedTransitionLine): its first is
// searched from the bottom row, the others from the line's course.
constexpr int kChainColumns = 8;
// Times a predicted bracket is widened (by 4) before its column is searched
// from the bottom row: 1e-3 about a point extrapolated from one point
// reaches 0.256, beyond Fig 1(a)'s steepest, 0.087 a column at gamma = 4.
constexpr int kWidenings = 4;
constexpr double kWidening = 4.0;
// The widest bracket's half-width over the first's.
constexpr double kWidest = [] {
  double w = 1.0;
  for (int k = 0; k < kWidenings; ++k) w *= kWidening;
  return w;
}();

// The parameters of column i at y.
model::Parameters parametersAt(const scene::Sweep& sweep, int i, double y) {
  return reducedRunAt(sweep, i, y).parameters;
}

// The saddle loop whose split changes sign within `width` of y at column i,
// from passing (below) to turning back (above), tried at each of the
// reduced equations' saddles there in each sense of turning; with its zero.
std::optional<std::pair<analysis::SaddleLoop, double>> loopAt(const scene::Sweep& sweep, int i,
                                                              double y, double width) {
  const model::Parameters p = parametersAt(sweep, i, y);
  for (const analysis::PhaseFixedPoint& f :
       analysis::findPhaseFixedPoints(model::ReducedModel(p), 16, 8)) {
    if (f.stability != analysis::Stability::kSaddle) continue;
    for (const int winding : {1, -1}) {
      analysis::SaddleLoop loop{.saddle = {f.phi, f.psi}, .winding = winding};
      const auto zero =
          analysis::saddleLoopZero(p, sweep.y->key.member, y, width / 4.0, loop, kLoopTolerance);
      if (zero && std::abs(*zero - y) <= width) return std::pair{loop, *zero};
    }
  }
  return std::nullopt;
}

// The below -> above change at column i inside a bracket about `predicted`,
// `step` either side, widened where an end is not what it should be
// (`below` at the bottom, not `below` at the top), then bisected; NaN where
// no such bracket is found within the y axis.
double predictedPoint(const scene::Sweep& sweep, int i, double predicted, double step, Motion below,
                      Motion above, double ytol) {
  const double yMin = std::min(sweep.y->from, sweep.y->to);
  const double yMax = std::max(sweep.y->from, sweep.y->to);
  for (int k = 0; k <= kWidenings; ++k, step *= kWidening) {
    const double lo = std::max(predicted - step, yMin), hi = std::min(predicted + step, yMax);
    if (!(lo < hi)) return kNaN;
    simulation::InitialState end;
    const Verdict atLo = probeAt(sweep, i, lo, below, above, nullptr, &end, 0.0);
    if (atLo.motion != below) continue;
    const Verdict atHi = probeAt(sweep, i, hi, below, above, &end, nullptr, 0.0);
    if (atHi.motion == below) continue;
    return bisect(sweep, i,
                  {.lo = lo,
                   .hi = hi,
                   .atLo = atLo.motion,
                   .atHi = atHi.motion,
                   .branch = end,
                   .periodLo = atLo.period,
                   .periodHi = atHi.period},
                  below, above, ytol);
  }
  return kNaN;
}

// Columns [first, last) in order. The first, and any whose predicted search
// fails, is searched from the bottom row (columnPoint). The others follow
// the line's course: the points before extrapolated (to second order from
// three), and
//  - with `loops`, where the change is a saddle loop's (its split changes
//    sign within kLoopWidth ytol of the change found), the loop's zero,
//    followed from column to column by a root finder on its split (a few
//    manifolds integrated over some tens of time units each, in place of a
//    bisection's twenty classifying runs of hundreds); where the loop is
//    lost (its saddle gone, as at kappa = 0.2, gamma > 2.1, where the
//    reduction's speed jumps before any loop forms), the change is found
//    again;
//  - else a bracket about the prediction, bisected (predictedPoint): a
//    dozen classifying runs in place of the column's rows and twenty.
// A loop's zero outside the y axis is no point (the bisection looks between
// its rows only); the loop is kept.
void chain(const scene::Sweep& sweep, int first, int last, Motion below, Motion above, double ytol,
           bool loops, std::vector<double>& found, std::vector<FoundBy>& foundBy) {
  std::optional<analysis::SaddleLoop> loop;
  std::vector<double> course;  // the points of the columns before, in order, since the last gap
  const double yMin = std::min(sweep.y->from, sweep.y->to);
  const double yMax = std::max(sweep.y->from, sweep.y->to);
  for (int i = first; i < last; ++i) {
    double& point = found[static_cast<std::size_t>(i)];
    FoundBy& how = foundBy[static_cast<std::size_t>(i)];
    // Where the course put this column's point: the prediction and the
    // widest bracket's half-width about it.
    std::optional<std::pair<double, double>> expected;
    if (!course.empty()) {
      const std::size_t n = course.size();
      const double* z = course.data() + n;
      const double predicted = n >= 3   ? 3.0 * z[-1] - 3.0 * z[-2] + z[-3]
                               : n == 2 ? 2.0 * z[-1] - z[-2]
                                        : z[-1];
      // What the extrapolation leaves unknown: the next order's difference.
      const double step = n >= 3   ? 0.5 * std::abs(z[-1] - 2.0 * z[-2] + z[-3]) + ytol
                          : n == 2 ? 0.25 * std::abs(z[-1] - z[-2]) + ytol
                                   : 1e-3 + ytol;
      expected = {predicted, step * kWidest + ytol};
      if (loop) {
        if (const auto zero =
                analysis::saddleLoopZero(parametersAt(sweep, i, predicted), sweep.y->key.member,
                                         predicted, step, *loop, kLoopTolerance)) {
          point = *zero >= yMin && *zero <= yMax ? *zero : kNaN;
          how = FoundBy::kLoop;
          course.push_back(*zero);
          continue;
        }
        loop.reset();
      } else {
        point = predictedPoint(sweep, i, predicted, step, below, above, ytol);
        if (std::isfinite(point)) {
          how = FoundBy::kBracket;
          course.push_back(point);
          continue;
        }
      }
    }
    point = columnPoint(sweep, i, below, above, ytol);
    how = FoundBy::kSearch;
    // A point searched where the course expected it (the bracket failed at
    // its ends, or the loop was lost) extends the course: the next column
    // extrapolates from the points before too, not from this one alone, a
    // narrower bracket than a one-point one widened (Fig 1(a)'s line from
    // gamma = 2.1 on, after the loop is lost: 4 % of its CPU time). One
    // elsewhere, another branch of the line or past a jump, starts anew.
    if (!std::isfinite(point) || !expected ||
        !(std::abs(point - expected->first) <= expected->second)) {
      course.clear();
    }
    if (!std::isfinite(point)) continue;
    course.push_back(point);
    if (!loops) continue;
    if (const auto l = loopAt(sweep, i, point, kLoopWidth * ytol)) {
      loop = l->first;
      course.back() = l->second;
      point = l->second >= yMin && l->second <= yMax ? l->second : kNaN;
      how = FoundBy::kSearchedLoop;
    }
  }
}

}  // namespace

ComputedLine reducedTransitionLine(const scene::Sweep& sweep, Motion below, Motion above,
                                   double ytol, unsigned threads, const std::string& name,
                                   bool loops) {
  if (sweep.isScan()) {
    throw std::invalid_argument("a computed line needs a sweep with two axes: " + sweep.path +
                                " has no y axis");
  }
  if (!(ytol > 0.0)) throw std::invalid_argument("ytol must be positive");
  std::vector<double> found(static_cast<std::size_t>(sweep.x.steps), kNaN);
  std::vector<FoundBy> foundBy(found.size(), FoundBy::kSearch);
  util::WorkerPool pool(threads);
  // A chain of columns is one task (chain): each column after its first
  // follows the line from the ones before it.
  const int chains = (sweep.x.steps + kChainColumns - 1) / kChainColumns;
  util::parallelFor(pool, static_cast<std::size_t>(chains), [&](std::size_t c) {
    const int first = static_cast<int>(c) * kChainColumns;
    chain(sweep, first, std::min(first + kChainColumns, sweep.x.steps), below, above, ytol, loops,
          found, foundBy);
  });
  ComputedLine line{name, {}, foundBy};
  for (int i = 0; i < sweep.x.steps; ++i) line.points.emplace_back(sweep.x.value(i), found[i]);
  return line;
}

ComputedLine saddleHomoclinicLine(const scene::Sweep& sweep, unsigned threads) {
  return reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 1e-6, threads,
                               "saddle-homoclinic", true);
}

ComputedLine circularZigzagLine(const scene::Sweep& sweep, unsigned threads) {
  return reducedTransitionLine(sweep, Motion::kCircular, Motion::kZigzag1, 1e-6, threads,
                               "circular-zigzag1");
}

}  // namespace spp::pipeline
