#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/orbit_continuation.h"
#include "integrate/rk4.h"
#include "model/parameter_list.h"
#include "simulation/run.h"
#include "support/direct_flow.h"
#include "support/parameters.h"

// Special points of branches of cycles followed in two parameters, each
// line checked against one-parameter continuation at its end; and what
// continuation says of orbits against direct simulation: the period, and
// the stability either side of a special point.
namespace spp::analysis {
namespace {

using test::Core;
using test::Dominant;
using test::dominantMultiplier;
using test::flow;
using test::growthPerPeriod;
using test::returnTime;
using test::settled;

const model::ParameterInfo& parameter(std::string_view key) { return *model::findParameter(key); }

const OrbitSpecialPoint* first(const OrbitBranch& b, OrbitSpecialType type) {
  for (const OrbitSpecialPoint& s : b.special) {
    if (s.type == type) return &s;
  }
  return nullptr;
}

// The line's end (q, p) is where one-parameter continuation in p at that q
// finds the same special point again, from an orbit `offset` away in p.
void expectOnTheLine(const model::Parameters& base, const model::ParameterInfo& p,
                     const model::ParameterInfo& q, const SpecialLine& line, OrbitSpecialType type,
                     double offset, double tolerance) {
  const SpecialLinePoint& end = line.points.back();
  model::Parameters at = base;
  q.of(at) = end.param2;
  p.of(at) = end.param + offset;
  const OrbitBranch b = continueOrbit(at, p, end.state, end.period,
                                      {.to = end.param - offset, .step = 0.002, .maxPoints = 20});
  const OrbitSpecialPoint* again = first(b, type);
  ASSERT_NE(again, nullptr) << b.stop;
  EXPECT_NEAR(again->at.param, end.param, tolerance);
}

// Zigzag-1 under gravity (gamma = 3, kappa = 0.2) loses stability at a
// torus point g = 0.62833; followed in gamma to 3.2.
TEST(OrbitLines, TheZigzag1TorusPointFollowedInGamma) {
  // From g = 1.2: at g = 0.65 the scene's start falls into a circular drift.
  const model::Parameters p = test::params(3.0, 0.2, 1.2);
  const OrbitBranch b =
      continueOrbit(p, parameter("g"), settled(p, 0.5, 0.1, 0.1), 8.4, {.to = 0.6, .step = 0.01});
  const OrbitSpecialPoint* torus = first(b, OrbitSpecialType::kTorus);
  ASSERT_NE(torus, nullptr) << b.stop;
  const SpecialLine line = continueOrbitSpecialLine(
      p, parameter("g"), parameter("gamma"), OrbitSpecialType::kTorus, torus->at.state,
      torus->at.period, torus->at.param, {.to = 3.2, .step = 0.02});
  ASSERT_GE(line.points.size(), 3u) << line.stop;
  EXPECT_EQ(line.stop.find("reached"), 0u) << line.stop;
  EXPECT_NEAR(line.points.front().param, torus->at.param, 1e-9);
  EXPECT_NEAR(line.points.back().param2, 3.2, 1e-12);
  std::printf("torus line: g = %.10f at gamma = 3.2 (%zu points)\n", line.points.back().param,
              line.points.size());
  expectOnTheLine(p, parameter("g"), parameter("gamma"), line, OrbitSpecialType::kTorus, 0.005,
                  1e-6);
}

// Asked to stop at its first torus point (settings.stopAt), the branch of
// the test above ends there, the point its last, though `to` lies far
// beyond (below the torus the orbit's period grows and followed on to
// g = 0.3 the branch is most of a minute of work).
TEST(OrbitLines, ABranchAskedToStopAtItsFirstTorusEndsThere) {
  const model::Parameters p = test::params(3.0, 0.2, 1.2);
  const OrbitBranch b = continueOrbit(p, parameter("g"), settled(p, 0.5, 0.1, 0.1), 8.4,
                                      {.to = 0.3, .step = 0.01, .stopAt = "torus"});
  ASSERT_EQ(b.special.size(), 1u) << b.stop;
  EXPECT_EQ(b.special.back().type, OrbitSpecialType::kTorus);
  EXPECT_EQ(b.stop, "stopped at the first torus point");
  EXPECT_NEAR(b.points.back().param, 0.628329341862, 1e-9);
  EXPECT_EQ(b.points.back().param, b.special.back().at.param);
}

// A torus point in g by direct simulation: the orbit continued to 0.01
// either side of it, perturbed by `size` along the leading multiplier's
// eigenvector and run for `periods`, decays on the side `stableAbove` says
// and grows on the other, at |mu| a period to `growthTolerance`; the direct
// flow's monodromy has that |mu| to 1e-5 of it; and each orbit's period is
// the direct flow's return time to 1e-8.
void expectTorusChangesStability(const model::Parameters& p, const OrbitSpecialPoint& torus,
                                 bool stableAbove, double size, int periods,
                                 double growthTolerance) {
  const model::ParameterInfo& g = parameter("g");
  for (const double side : {0.01, -0.01}) {
    model::Parameters at = p;
    at.g = torus.at.param + side;
    model::Parameters from = p;
    from.g = torus.at.param;
    const OrbitBranch near =
        continueOrbit(from, g, torus.at.state, torus.at.period, {.to = at.g, .step = 0.002});
    ASSERT_NEAR(near.points.back().param, at.g, 1e-12) << near.stop;
    const OrbitPoint& o = near.points.back();
    const model::FullModel m(at);
    const double rate = growthPerPeriod(m, o.state, o.period, size, periods);
    const double period = returnTime(m, o.state, o.period);
    const std::complex<double> mu = dominantMultiplier(m, o.state, o.period).multiplier;
    std::printf(
        "g = %.6f: period %.12f (shooting) %.12f (simulation), |mu| %.6f (continuation) %.6f "
        "(simulation), growth %.6f a period\n",
        at.g, o.period, period, o.largestMultiplier(), std::abs(mu), rate);
    EXPECT_NEAR(std::abs(mu), o.largestMultiplier(), 1e-5 * o.largestMultiplier());
    EXPECT_NEAR(period, o.period, 1e-8);
    const bool stable = (side > 0) == stableAbove;
    EXPECT_EQ(o.stable, stable);
    EXPECT_EQ(rate < 1.0, stable) << rate;
    EXPECT_NEAR(rate, o.largestMultiplier(), growthTolerance);
  }
}

// Zigzag-1 (gamma = 3, kappa = 0.2) at its torus point g = 0.628329: stable
// above it.
TEST(OrbitLines, TheZigzag1TorusPointChangesStabilityInDirectSimulation) {
  const model::Parameters p = test::params(3.0, 0.2, 1.2);
  const OrbitBranch b =
      continueOrbit(p, parameter("g"), settled(p, 0.5, 0.1, 0.1), 8.4, {.to = 0.6});
  const OrbitSpecialPoint* torus = first(b, OrbitSpecialType::kTorus);
  ASSERT_NE(torus, nullptr) << b.stop;
  expectTorusChangesStability(p, *torus, true, 1e-4, 50, 2e-3);
}

// Zigzag-2 under gravity (gamma = 3, kappa = 0.2) is stable between its
// two torus points, g = 0.885959 and 1.480947 (Fig 4's scan has it over
// 0.9 < g < 1.475). Beyond either |mu| is some 1.25 at 0.01: a perturbation
// of 1e-6 over 20 periods stays linear. Their pair of multipliers turns
// 0.2-0.3 of a circle a period, so the largest distance over two periods
// reads the growth only to 1-2 % (0.016 off at g = 0.895959).
TEST(OrbitLines, TheGravityZigzag2ToriChangeStabilityInDirectSimulation) {
  const model::Parameters p = test::params(3.0, 0.2, 1.0);
  const model::FullModel::Core start = settled(p, 0.1, -1.0, 0.1);
  for (const double to : {1.5, 0.87}) {
    const OrbitBranch b = continueOrbit(p, parameter("g"), start, 18.8, {.to = to});
    const OrbitSpecialPoint* torus = first(b, OrbitSpecialType::kTorus);
    ASSERT_NE(torus, nullptr) << b.stop;
    EXPECT_NEAR(torus->at.param, to > 1.0 ? 1.48094722503 : 0.885958756547, 1e-8);
    expectTorusChangesStability(p, *torus, to < 1.0, 1e-6, 20, 0.03);
  }
}

// The same fold of cycles followed in gamma to 4.02, in small steps (the
// period weighs in the arclength), checked at the end by one-parameter
// continuation through it from an orbit 1e-4 below (shooting from the fold's
// orbit finds no orbit much farther away: they part as the square root).
TEST(OrbitLines, TheElectricZigzag2FoldOfCyclesFollowedInGamma) {
  const model::Parameters p = test::params(4.0, 0.5, 0.0, 0.78);
  const OrbitBranch b = continueOrbit(p, parameter("h"), settled(p, 0.5, 0.1, 0.4), 17.5,
                                      {.to = 0.9, .maxPoints = 90});
  const OrbitSpecialPoint* fold = first(b, OrbitSpecialType::kFoldOfCycles);
  ASSERT_NE(fold, nullptr) << b.stop;
  const SpecialLine line = continueOrbitSpecialLine(
      p, parameter("h"), parameter("gamma"), OrbitSpecialType::kFoldOfCycles, fold->at.state,
      fold->at.period, fold->at.param, {.to = 4.02, .step = 0.002, .maxStep = 0.01});
  ASSERT_GE(line.points.size(), 3u) << line.stop;
  EXPECT_EQ(line.stop.find("reached"), 0u) << line.stop;
  std::printf("fold-of-cycles line: h = %.10f at gamma = 4.02 (%zu points)\n",
              line.points.back().param, line.points.size());
  expectOnTheLine(p, parameter("h"), parameter("gamma"), line, OrbitSpecialType::kFoldOfCycles,
                  -1e-4, 1e-6);
}

// The upper fold of cycles of zigzag-2 under the electric-like force
// (kappa = 0.5; h = 0.80495 at gamma = 4, 0.523131 at gamma = 3) by direct
// simulation: a little below it (`below`) the branch has two orbits, the
// one before the fold decays and the one beyond grows.
struct FoldCase {
  double gamma, hStart, period, fold;
  // How far below the fold: beyond it at gamma = 3 the branch's |mu|
  // reaches 5e5 within 0.004, where its steps stall.
  double below;
  const char* name;  // the test's, for ctest -R
};
void PrintTo(const FoldCase& c, std::ostream* os) { *os << "gamma " << c.gamma; }

class ElectricZigzag2Fold : public ::testing::TestWithParam<FoldCase> {};

TEST_P(ElectricZigzag2Fold, ChangesStabilityInDirectSimulation) {
  const FoldCase c = GetParam();
  const model::Parameters p = test::params(c.gamma, 0.5, 0.0, c.hStart);
  const model::ParameterInfo& h = parameter("h");
  const OrbitBranch b = continueOrbit(p, h, settled(p, 0.5, 0.1, 0.4), c.period,
                                      {.to = c.hStart + 0.12, .maxPoints = 150});
  const OrbitSpecialPoint* fold = first(b, OrbitSpecialType::kFoldOfCycles);
  ASSERT_NE(fold, nullptr) << b.stop;
  EXPECT_NEAR(fold->at.param, c.fold, 1e-6);
  const double below = fold->at.param - c.below;
  for (const bool beyond : {false, true}) {
    // The branch's point nearest `below` on that side of the fold.
    std::size_t k = beyond ? fold->after + 1 : 0;
    for (std::size_t i = k; i < (beyond ? b.points.size() : fold->after + 1); ++i) {
      if (std::abs(b.points[i].param - below) < std::abs(b.points[k].param - below)) k = i;
    }
    ASSERT_LT(std::abs(b.points[k].param - below), c.below) << "the branch reaches below the fold";
    model::Parameters from = p;
    from.h = b.points[k].param;
    const OrbitBranch near =
        continueOrbit(from, h, b.points[k].state, b.points[k].period, {.to = below, .step = 0.001});
    ASSERT_NEAR(near.points.back().param, below, 1e-12) << near.stop;
    const OrbitPoint& o = near.points.back();
    model::Parameters at = p;
    at.h = below;
    const model::FullModel m(at);
    // Beyond the fold |mu| is 1e4: a perturbation of 1e-9 over one period
    // stays small enough to be linear.
    const double rate = beyond ? growthPerPeriod(m, o.state, o.period, 1e-9, 1)
                               : growthPerPeriod(m, o.state, o.period);
    // From 0.9 of the period: at gamma = 3 the orbit crosses its section at
    // 0.58 of it too.
    const double period = returnTime(m, o.state, o.period, 0.9);
    std::printf(
        "h = %.6f %s the fold: period %.12f (shooting) %.12f (simulation), |mu| %.6f, "
        "growth %.6f a period\n",
        below, beyond ? "beyond" : "before", o.period, period, o.largestMultiplier(), rate);
    // The shooting's orbit (RK4, h = 0.005) is off the true one by its
    // truncation error times |mu|: 1e-5 in the period beyond the fold.
    EXPECT_NEAR(period, o.period, beyond ? 1e-4 : 1e-8);
    EXPECT_EQ(o.stable, !beyond);
    if (beyond) {
      EXPECT_GT(rate, 1.0);
    } else {
      EXPECT_LT(rate, 1.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(OrbitLines, ElectricZigzag2Fold,
                         ::testing::Values(FoldCase{4.0, 0.78, 17.5, 0.804949, 0.01, "Gamma4"},
                                           FoldCase{3.0, 0.5, 21.0, 0.523131, 0.002, "Gamma3"}),
                         [](const ::testing::TestParamInfo<FoldCase>& param) {
                           return std::string(param.param.name);
                         });

}  // namespace
}  // namespace spp::analysis

namespace spp::analysis {
namespace {

// Electric zigzag-2 followed down in h loses stability where a real
// multiplier goes through +1 with the branch not turning: a branch point of
// cycles (on the orbit's half-period map a multiplier through -1), not a
// fold (none is flagged). Located at gamma = 3 from two starts, which agree
// to 1e-9 (on the full period's equations, by their bordered determinant,
// they differed by 4.1e-8), and
// at gamma = 4 (the lower end of Fig 9(b)'s zigzag-2, which the scan by
// simulation puts between its grid points 0.48 and 0.51); the stability on
// either side by direct simulation.
struct BranchPointCase {
  double gamma, hStart, hEnd, vx, vy, sx, guess;
};

const OrbitSpecialPoint& onlyBranchPoint(const OrbitBranch& b) {
  EXPECT_EQ(b.special.size(), 1u) << b.stop;
  EXPECT_EQ(first(b, OrbitSpecialType::kFoldOfCycles), nullptr);
  const OrbitSpecialPoint* bp = first(b, OrbitSpecialType::kBranchPoint);
  if (!bp) throw std::runtime_error("no branch point: " + b.stop);
  return *bp;
}

OrbitBranch zigzag2Branch(const BranchPointCase& c) {
  const model::Parameters p = test::params(c.gamma, 0.5, 0.0, c.hStart);
  return continueOrbit(p, parameter("h"), settled(p, c.vx, c.vy, c.sx), c.guess,
                       {.to = c.hEnd, .step = 0.001});
}

TEST(OrbitLines, TheElectricZigzag2LosesStabilityAtABranchPointOfCyclesNotAFold) {
  const OrbitBranch near = zigzag2Branch({3.0, 0.362, 0.354, 0.5, 0.1, 0.4, 26.0});
  const OrbitSpecialPoint& bp = onlyBranchPoint(near);
  EXPECT_NEAR(bp.at.param, 0.3575995, 1e-6);
  for (const OrbitPoint& q : near.points) {
    EXPECT_EQ(q.motion.motion, Motion::kZigzag2) << q.param;
    if (std::abs(q.param - bp.at.param) > 1e-4) {
      EXPECT_EQ(q.stable, q.param > bp.at.param) << q.param;
    }
  }
  // A branch from further away finds the same point: a property of the
  // orbit, not of where the branch started.
  const OrbitBranch far = zigzag2Branch({3.0, 0.45, 0.354, 0.5, 0.1, 0.4, 21.3});
  EXPECT_NEAR(onlyBranchPoint(far).at.param, bp.at.param, 1e-9);

  const OrbitBranch other = zigzag2Branch({4.0, 0.53, 0.50, 0.5, 0.5, 0.1, 19.0});
  const OrbitSpecialPoint& bp4 = onlyBranchPoint(other);
  // Between the Fig 9(b) scan's grid points 0.48 and 0.51, where its
  // zigzag-2 begins; docs/continuation.md quotes it to seven digits.
  EXPECT_NEAR(bp4.at.param, 0.5087685, 1e-6);
  std::printf("branch points of cycles: h = %.9f (gamma 3), %.9f (from h = 0.45), %.9f (gamma 4)\n",
              bp.at.param, far.special.front().at.param, bp4.at.param);
}

// The branch point of cycles at gamma = 4 (h = 0.5087685, the lower end of
// Fig 9(b)'s zigzag-2) followed in gamma, on the half-period map of the
// orbit's mirror (x -> -x half a period on): down to gamma = 3 it lands on
// the branch point one-parameter continuation locates there (0.3575995: a
// bisection on the branch's arclength, where the line is Newton's method
// on the orbit and the test together); and at gamma = 3.5, where neither
// was tuned, one-parameter continuation through the line's h finds a
// branch point again, to 1e-9 (3.6e-8 when one-parameter continuation
// followed the full period's equations).
TEST(OrbitLines, TheElectricZigzag2BranchPointOfCyclesFollowedInGamma) {
  const OrbitBranch b = zigzag2Branch({4.0, 0.53, 0.50, 0.5, 0.5, 0.1, 19.0});
  const OrbitSpecialPoint& bp = onlyBranchPoint(b);
  const model::Parameters p = test::params(4.0, 0.5, 0.0, 0.53);
  auto line = [&](double to) {
    return continueOrbitSpecialLine(p, parameter("h"), parameter("gamma"),
                                    OrbitSpecialType::kBranchPoint, bp.at.state, bp.at.period,
                                    bp.at.param, {.to = to, .maxStep = 0.1});
  };
  const SpecialLine down = line(3.0);
  EXPECT_EQ(down.stop.find("reached"), 0u) << down.stop;
  EXPECT_EQ(down.name, "branch-point");
  ASSERT_GE(down.points.size(), 3u);
  EXPECT_NEAR(down.points.back().param2, 3.0, 1e-12);
  EXPECT_NEAR(down.points.back().param, 0.3575995, 1e-6);
  for (std::size_t i = 1; i < down.points.size(); ++i) {
    EXPECT_LT(down.points[i].param, down.points[i - 1].param);  // h falls as gamma falls
  }
  const SpecialLine half = line(3.5);
  EXPECT_EQ(half.stop.find("reached"), 0u) << half.stop;
  ASSERT_FALSE(half.points.empty());
  EXPECT_NEAR(half.points.back().param2, 3.5, 1e-12);
  // The branch at gamma = 3.5, from zigzag-2 at h = 0.5 downwards.
  const OrbitBranch at35 = zigzag2Branch({3.5, 0.5, 0.42, 0.5, 0.5, 0.1, 19.33});
  std::printf(
      "branch-point line: h = %.10f at gamma = 3, %.10f at 3.5 (%zu, %zu points); the branch at "
      "3.5: %.10f\n",
      down.points.back().param, half.points.back().param, down.points.size(), half.points.size(),
      onlyBranchPoint(at35).at.param);
  EXPECT_NEAR(onlyBranchPoint(at35).at.param, half.points.back().param, 1e-9);
}

// The other branch at the branch point of cycles (gamma = 3, kappa = 0.5,
// h = 0.3575995): started from the symmetric zigzag-2 along the direction
// that breaks its mirror symmetry, its orbits are not their own mirror images
// half a period on (by direct simulation: sigma phi_{T/2}(u0) - u0 grows
// along the branch from the 2e-3 it starts at), their period is the direct
// flow's return time, and the branch starts at the branch point (its
// parameter within 1e-5 of it: a pitchfork, p - p_b ~ amplitude^2). It runs
// below the branch point, steeply (the asymmetry reaches 0.4 within 1e-3 in
// h), stable down to its fold of cycles, below.
TEST(OrbitLines, TheOtherBranchAtTheElectricZigzag2BranchPointBreaksItsMirrorSymmetry) {
  const BranchPointCase c{3.0, 0.362, 0.354, 0.5, 0.1, 0.4, 26.0};
  const OrbitBranch symmetric = zigzag2Branch(c);
  const OrbitSpecialPoint& bp = onlyBranchPoint(symmetric);
  const model::Parameters p = test::params(c.gamma, 0.5, 0.0, c.hStart);
  const model::ParameterInfo& h = parameter("h");
  const OrbitGuess guess =
      orbitNearCycleBranchPoint(p, h, bp.at.state, bp.at.period, bp.at.param, 1e-3);
  EXPECT_NEAR(guess.param, bp.at.param, 1e-5);
  EXPECT_NEAR(guess.period, bp.at.period, 1e-2);
  const Core mirror(-1.0, 1.0, 1.0, -1.0);
  auto asymmetry = [&](double at, const Core& u0, double period) {
    model::Parameters here = p;
    here.h = at;
    return (mirror.cwiseProduct(flow(model::FullModel(here), u0, 0.5 * period)) - u0).norm();
  };
  const double initial = asymmetry(guess.param, guess.state, guess.period);
  EXPECT_GT(initial, 1e-4);
  model::Parameters from = p;
  from.h = guess.param;
  const OrbitBranch other = continueOrbit(from, h, guess.state, guess.period,
                                          {.to = 0.35, .step = 0.001, .maxPoints = 40});
  ASSERT_GE(other.points.size(), 10u) << other.stop;
  const OrbitPoint& far = other.points.back();
  const double last = asymmetry(far.param, far.state, far.period);
  model::Parameters end = p;
  end.h = far.param;
  const double period = returnTime(model::FullModel(end), far.state, far.period);
  std::printf(
      "the other branch: from h = %.9f (branch point %.9f), asymmetry %.3g; at h = %.6f "
      "asymmetry %.3g, period %.10f (shooting) %.10f (simulation), |mu| %.4f, %s\n",
      guess.param, bp.at.param, initial, far.param, last, far.period, period,
      far.largestMultiplier(), std::string(toString(far.motion.motion)).c_str());
  EXPECT_GT(last, 10.0 * initial);
  // The shooting's truncation error (RK4, h = 0.005), amplified as beyond
  // the fold of cycles by |mu| = 38 there: 7e-7 measured. (Further on, the
  // branch turns back above the branch point with |mu| near 1e4, where the
  // two periods part by 3e-4.)
  EXPECT_NEAR(period, far.period, 5e-6);
  // The pitchfork is supercritical: the new orbits are stable below the
  // branch point, where the symmetric one is not, down to their own fold of
  // cycles (0.3562298 at gamma = 3: this code's own number, which the
  // stability on either side bracket); beyond it the branch turns back,
  // unstable. By direct simulation at h = 0.357 a perturbation decays.
  const OrbitSpecialPoint* fold = first(other, OrbitSpecialType::kFoldOfCycles);
  ASSERT_NE(fold, nullptr) << other.stop;
  EXPECT_NEAR(fold->at.param, 0.3562298, 1e-6);
  std::size_t nearest = 0;
  for (std::size_t i = 0; i <= fold->after; ++i) {
    const OrbitPoint& q = other.points[i];
    if (q.param < bp.at.param - 1e-4 && q.param > fold->at.param + 1e-4) {
      EXPECT_TRUE(q.stable) << q.param;
    }
    if (std::abs(q.param - 0.357) < std::abs(other.points[nearest].param - 0.357)) nearest = i;
  }
  EXPECT_FALSE(other.points.back().stable);
  const OrbitPoint& o = other.points[nearest];
  ASSERT_NEAR(o.param, 0.357, 1e-4);
  model::Parameters here = p;
  here.h = o.param;
  const double rate = growthPerPeriod(model::FullModel(here), o.state, o.period, 1e-4, 6);
  std::printf("at h = %.6f: |mu| %.6f, growth %.6f a period\n", o.param, o.largestMultiplier(),
              rate);
  EXPECT_LT(rate, 1.0);
  EXPECT_NEAR(rate, o.largestMultiplier(), 0.02);
}

// Where the orbit has no mirror image of itself half a period on (the
// circular drift, whose mirror image turns the other way), a branch point
// is not followed; and an orbit with one that is not at a branch point
// (zigzag-1 at its torus) is not on the line.
TEST(OrbitLines, ABranchPointLineNeedsAMirrorSymmetricOrbitAtABranchPoint) {
  const model::Parameters drift = test::params(3.0, 0.2, 0.7);
  const OrbitBranch d = continueOrbit(drift, parameter("g"), settled(drift, -0.5, 0.1, 0.1), 10.97,
                                      {.to = 0.69, .maxPoints = 2});
  ASSERT_FALSE(d.points.empty()) << d.stop;
  EXPECT_EQ(d.points.front().motion.motion, Motion::kCircularDrift);
  try {
    continueOrbitSpecialLine(drift, parameter("g"), parameter("gamma"),
                             OrbitSpecialType::kBranchPoint, d.points.front().state,
                             d.points.front().period, d.points.front().param, {.to = 3.2});
    ADD_FAILURE() << "a circular drift's branch point line";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mirror image"), std::string::npos) << e.what();
  }
  const model::Parameters zig = test::params(3.0, 0.2, 1.2);
  const OrbitBranch z = continueOrbit(zig, parameter("g"), settled(zig, 0.5, 0.1, 0.1), 8.4,
                                      {.to = 0.6, .step = 0.01});
  const OrbitSpecialPoint* torus = first(z, OrbitSpecialType::kTorus);
  ASSERT_NE(torus, nullptr) << z.stop;
  try {
    continueOrbitSpecialLine(zig, parameter("g"), parameter("gamma"),
                             OrbitSpecialType::kBranchPoint, torus->at.state, torus->at.period,
                             torus->at.param, {.to = 3.2});
    ADD_FAILURE() << "a branch point line from zigzag-1's torus";
  } catch (const std::invalid_argument& e) {
    // It has the mirror: what it lacks is the point.
    EXPECT_NE(std::string(e.what()).find("no special point near the start"), std::string::npos)
        << e.what();
  }
}

TEST(OrbitLines, TheElectricZigzag2BranchPointChangesStabilityInDirectSimulation) {
  const BranchPointCase c{3.0, 0.362, 0.354, 0.5, 0.1, 0.4, 26.0};
  const OrbitBranch b = zigzag2Branch(c);
  const OrbitSpecialPoint& bp = onlyBranchPoint(b);
  const model::ParameterInfo& h = parameter("h");
  for (const double side : {+0.002, -0.002}) {
    const double at = bp.at.param + side;
    // From the branch's orbit nearest `at` on that side, not from the branch
    // point itself, where the crossing branch could take over.
    std::size_t k = side > 0.0 ? 0 : bp.after + 1;
    for (std::size_t i = k; i < (side > 0.0 ? bp.after + 1 : b.points.size()); ++i) {
      if (std::abs(b.points[i].param - at) < std::abs(b.points[k].param - at)) k = i;
    }
    model::Parameters from = test::params(c.gamma, 0.5, 0.0, b.points[k].param);
    const OrbitBranch to =
        continueOrbit(from, h, b.points[k].state, b.points[k].period, {.to = at, .step = 0.0005});
    ASSERT_NEAR(to.points.back().param, at, 1e-12) << to.stop;
    const OrbitPoint& o = to.points.back();
    EXPECT_EQ(o.motion.motion, Motion::kZigzag2) << o.motion.reason;
    model::Parameters here = from;
    here.h = at;
    const model::FullModel m(here);
    const bool grows = side < 0.0;
    // Sizes and spans that keep the perturbation linear and well above the
    // 1e-9 by which the fine run's orbit differs from the shooting's.
    const double rate = grows ? growthPerPeriod(m, o.state, o.period, 1e-6, 1)
                              : growthPerPeriod(m, o.state, o.period, 1e-4, 6);
    const double period = returnTime(m, o.state, o.period);
    std::printf("h = %.6f: period %.12f (shooting) %.12f (simulation), |mu| %.6f, growth %.6f\n",
                at, o.period, period, o.largestMultiplier(), rate);
    EXPECT_NEAR(period, o.period, 1e-7);
    EXPECT_EQ(o.stable, !grows);
    EXPECT_EQ(rate > 1.0, grows) << rate;
    EXPECT_NEAR(rate, o.largestMultiplier(), 0.01 * o.largestMultiplier());
  }
}

// Gravity zigzag-2 (gamma = 3, kappa = 0.2), unstable above its upper
// torus (g = 1.480947): a real multiplier goes through +1 at g =
// 1.5032269, where the orbits that break its mirror symmetry branch off,
// below it (a subcritical pitchfork of cycles). The symmetric branch goes
// on through it, its own mirror image half a period on at every point, and
// the point is the same from every start and step. Followed on the full
// period's equations it was not: from the start 1300 it turned onto the
// asymmetric orbits there, reported as a fold of cycles at 1.5032419, and
// the point moved by up to 1e-4 with the steps. By direct simulation the
// half-period map's multiplier crosses -1 there.
TEST(OrbitLines, TheGravityZigzag2BranchPointIsTheSameFromEveryStartAndStep) {
  const model::Parameters p = test::params(3.0, 0.2, 1.0);
  const model::ParameterInfo& g = parameter("g");
  struct Start {
    double transient, maxStep;
  };
  std::vector<OrbitBranch> branches;
  for (const Start s : {Start{1000.0, 0.05}, Start{1300.0, 0.05}, Start{1000.0, 0.1}}) {
    branches.push_back(continueOrbit(p, g, settled(p, 0.1, -1.0, 0.1, s.transient), 18.8,
                                     {.to = 1.52, .maxStep = s.maxStep}));
    const OrbitBranch& b = branches.back();
    EXPECT_EQ(b.stop, "reached g = 1.52") << s.transient;
    EXPECT_EQ(first(b, OrbitSpecialType::kFoldOfCycles), nullptr) << s.transient;
    const OrbitSpecialPoint* bp = first(b, OrbitSpecialType::kBranchPoint);
    ASSERT_NE(bp, nullptr) << s.transient << ": " << b.stop;
    std::printf("start %.0f, steps to %.2f: branch point at g = %.12f\n", s.transient, s.maxStep,
                bp->at.param);
    EXPECT_NEAR(bp->at.param, 1.5032268635, 1e-9);
    for (const OrbitPoint& q : b.points) {
      if (q.param < 1.47) continue;
      model::Parameters at = p;
      at.g = q.param;
      EXPECT_LT(test::mirrorMiss(model::FullModel(at), q.state, q.period), 1e-6) << q.param;
    }
  }
  const OrbitBranch& b = branches.front();
  const OrbitSpecialPoint& bp = *first(b, OrbitSpecialType::kBranchPoint);
  model::Parameters atBp = p;
  atBp.g = bp.at.param;
  double lambda[2];
  for (int k = 0; k < 2; ++k) {
    model::Parameters at = p;
    at.g = bp.at.param + (k == 0 ? -1e-4 : 1e-4);
    // From the branch's orbit before or after the point, not from the point
    // itself, where the full period's equations are singular.
    const OrbitPoint& o = b.points[k == 0 ? bp.after : bp.after + 1];
    model::Parameters from = p;
    from.g = o.param;
    const OrbitBranch near = continueOrbit(from, g, o.state, o.period, {.to = at.g, .step = 2e-4});
    ASSERT_NEAR(near.points.back().param, at.g, 1e-12) << near.stop;
    lambda[k] = test::halfMapMultiplierNearMinusOne(model::FullModel(at), near.points.back().state,
                                                    near.points.back().period);
  }
  std::printf("the half map's multiplier by direct simulation: %.8f at g - 1e-4, %.8f at + 1e-4\n",
              lambda[0], lambda[1]);
  EXPECT_LT((lambda[0] + 1.0) * (lambda[1] + 1.0), 0.0);
  // Where it crosses, linearly between them: 1.8e-6 above the point (the
  // shooting's RK4 moves its multipliers by some 5e-5, dlambda/dg = 65).
  const double crossing = bp.at.param - 1e-4 + 2e-4 * (-1.0 - lambda[0]) / (lambda[1] - lambda[0]);
  std::printf("the direct flow's crossing: g = %.9f\n", crossing);
  EXPECT_NEAR(crossing, bp.at.param, 3e-6);
  // The asymmetric orbits, started at the point, lie below it.
  const OrbitGuess other =
      orbitNearCycleBranchPoint(atBp, g, bp.at.state, bp.at.period, bp.at.param, 1e-3);
  EXPECT_LT(other.param, bp.at.param);
  model::Parameters from = p;
  from.g = other.param;
  const OrbitBranch asymmetric = continueOrbit(from, g, other.state, other.period,
                                               {.to = 1.50, .step = 1e-4, .maxPoints = 12});
  ASSERT_GE(asymmetric.points.size(), 12u) << asymmetric.stop;
  for (const OrbitPoint& q : asymmetric.points) {
    EXPECT_LT(q.param, bp.at.param);
    model::Parameters at = p;
    at.g = q.param;
    EXPECT_GT(test::mirrorMiss(model::FullModel(at), q.state, q.period), 1e-4) << q.param;
  }
}

}  // namespace
}  // namespace spp::analysis

namespace spp::analysis {
namespace {

// Gravity zigzag-2 (gamma = 3, kappa = 0.2) followed down from g = 1, on
// its half map: past its torus point the multiplier grows past 1e6, where
// the branch ends, saying so, in under 300 orbits. Its half map's Newton
// would go on (on the full period's equations it stalled at 1.7e4 after
// 1,068 orbits, 12 s); through |mu| 1e12 it reported period doublings of
// noise.
TEST(OrbitLines, AMirrorSymmetricBranchEndsBeforeItsMultiplierPassesAMillion) {
  const model::Parameters p = test::params(3.0, 0.2, 1.0);
  const OrbitBranch b =
      continueOrbit(p, parameter("g"), settled(p, 0.1, -1.0, 0.1), 18.8, {.to = 0.5});
  std::printf("%zu orbits: %s (|mu| %.3g)\n", b.points.size(), b.stop.c_str(),
              b.points.back().largestMultiplier());
  EXPECT_EQ(b.stop.rfind("stopped at g = 0.810", 0), 0u) << b.stop;
  EXPECT_NE(b.stop.find("beyond it the largest multiplier passes 1e+06"), std::string::npos)
      << b.stop;
  EXPECT_LT(b.points.size(), 400u);
  EXPECT_LT(b.points.back().largestMultiplier(), 1e6);
  EXPECT_GT(b.points.back().largestMultiplier(), 1e5);
  ASSERT_EQ(b.special.size(), 1u) << b.stop;
  EXPECT_EQ(b.special[0].type, OrbitSpecialType::kTorus);
  EXPECT_NEAR(b.special[0].at.param, 0.885958756547, 1e-9);
}

// The asymmetric orbits born at that zigzag-2's branch point of cycles (g =
// 1.5032269), followed down on the full period's equations: their
// multiplier grows past 1e5, where single shooting's Newton converges only
// in steps that never grow again. The branch ends there (g = 1.4235 here,
// 1.4309 from the command line's start: where the steps give out depends on
// them), saying so, with its largest multiplier.
TEST(OrbitLines, ABranchWhoseStepsStallEndsThereNamingItsMultiplier) {
  const model::Parameters p = test::params(3.0, 0.2, 1.0);
  const model::ParameterInfo& g = parameter("g");
  const OrbitBranch symmetric = continueOrbit(p, g, settled(p, 0.1, -1.0, 0.1), 18.8, {.to = 1.52});
  const OrbitSpecialPoint* bp = first(symmetric, OrbitSpecialType::kBranchPoint);
  ASSERT_NE(bp, nullptr) << symmetric.stop;
  model::Parameters at = p;
  at.g = bp->at.param;
  const OrbitGuess other =
      orbitNearCycleBranchPoint(at, g, bp->at.state, bp->at.period, bp->at.param, 1e-3);
  at.g = other.param;
  const OrbitBranch b = continueOrbit(at, g, other.state, other.period, {.to = 1.3});
  std::printf("%zu orbits: %s\n", b.points.size(), b.stop.c_str());
  EXPECT_EQ(b.stop.rfind("no progress beyond g = 1.4", 0), 0u) << b.stop;
  EXPECT_NE(b.stop.find("the largest multiplier"), std::string::npos) << b.stop;
  EXPECT_LT(b.points.size(), 1000u);
  EXPECT_GT(b.points.back().largestMultiplier(), 1e5);
}

}  // namespace
}  // namespace spp::analysis

namespace spp::analysis {
namespace {

// The asymmetric orbits born at the electric zigzag-2's branch point of
// cycles at gamma = 4 (h = 0.5087685) are stable only just below it: their
// critical multiplier runs from +1 at the branch point down to 0, turns
// with the next one as a complex pair through the left half plane, and,
// real again, crosses -1: a period doubling, the first of a cascade. Each
// branch of the cascade is started at the doubling before
// (orbitNearPeriodDoubling) and followed down in h to its own.
struct Cascade {
  model::Parameters p;
  // branches[k]: the orbits of 2^k times the first's period, each ending at
  // its period doubling (the first from the branch point to below its own).
  std::vector<OrbitBranch> branches;
  std::vector<OrbitGuess> starts;  // the doubled orbits' first, starts[k] of branches[k + 1]
};

Cascade asymmetricZigzag2Cascade(int doublings) {
  const OrbitBranch symmetric = zigzag2Branch({4.0, 0.53, 0.50, 0.5, 0.5, 0.1, 19.0});
  const OrbitSpecialPoint& bp = onlyBranchPoint(symmetric);
  Cascade c{test::params(4.0, 0.5, 0.0, 0.53), {}, {}};
  const model::ParameterInfo& h = parameter("h");
  const OrbitGuess asymmetric =
      orbitNearCycleBranchPoint(c.p, h, bp.at.state, bp.at.period, bp.at.param, 1e-3);
  model::Parameters at = c.p;
  at.h = asymmetric.param;
  // Past the first doubling (at 0.5084153) to 0.5082, where the orbits
  // below it are checked.
  c.branches.push_back(continueOrbit(at, h, asymmetric.state, asymmetric.period,
                                     {.to = 0.5082, .step = 1e-4, .maxStep = 1e-4}));
  for (int k = 1; k < doublings; ++k) {
    const OrbitSpecialPoint* pd = first(c.branches.back(), OrbitSpecialType::kPeriodDoubling);
    if (!pd) throw std::runtime_error("no period doubling: " + c.branches.back().stop);
    at.h = pd->at.param;
    c.starts.push_back(
        orbitNearPeriodDoubling(at, h, pd->at.state, pd->at.period, pd->at.param, 1e-3));
    at.h = c.starts.back().param;
    // The arclength is mostly the period's (dT/dh is some -450 on the
    // doubled branch): steps that grow with it.
    const double maxStep = 2e-3 * std::pow(2.0, k - 1);
    c.branches.push_back(continueOrbit(
        at, h, c.starts.back().state, c.starts.back().period,
        {.to = 0.5082, .step = 1e-4, .maxStep = maxStep, .stopAt = "period-doubling"}));
  }
  return c;
}

// The orbit at h = value on the branch: continued there from the branch's
// orbit nearest it.
OrbitPoint orbitAt(const model::Parameters& p, const OrbitBranch& b, double value) {
  const OrbitPoint* from = &b.points.front();
  for (const OrbitPoint& q : b.points) {
    if (std::abs(q.param - value) < std::abs(from->param - value)) from = &q;
  }
  model::Parameters at = p;
  at.h = from->param;
  const OrbitBranch to = continueOrbit(at, parameter("h"), from->state, from->period,
                                       {.to = value, .step = 1e-5, .maxStep = 1e-4});
  if (to.points.empty() || !(std::abs(to.points.back().param - value) < 1e-12)) {
    throw std::runtime_error("no orbit at h = " + std::to_string(value) + ": " + to.stop);
  }
  return to.points.back();
}

// The first doubling: the multiplier -1 there; either side of it, by direct
// simulation, a real negative multiplier of the size continuation gives, a
// perturbation decaying above and growing below; and the doubled orbit,
// born below (where the old one is unstable) and stable there: the
// doubling is supercritical. By direct simulation it closes after its
// period, twice the old one's, and not after half of it.
TEST(OrbitLines, TheAsymmetricElectricZigzag2PeriodDoublesInDirectSimulation) {
  const Cascade c = asymmetricZigzag2Cascade(2);
  const OrbitBranch& once = c.branches[0];
  const OrbitSpecialPoint* pd = first(once, OrbitSpecialType::kPeriodDoubling);
  ASSERT_NE(pd, nullptr) << once.stop;
  // This code's own number, which the stability on either side brackets.
  EXPECT_NEAR(pd->at.param, 0.5084153, 1e-6);
  std::complex<double> flip = pd->at.multipliers[0];
  for (const std::complex<double> mu : pd->at.multipliers) {
    if (std::abs(mu + 1.0) < std::abs(flip + 1.0)) flip = mu;
  }
  EXPECT_NEAR(std::abs(flip + 1.0), 0.0, 1e-6) << flip;
  const double bp = once.points.front().param;
  for (const OrbitPoint& q : once.points) {
    if (q.param < bp - 1e-4 && std::abs(q.param - pd->at.param) > 2e-5) {
      EXPECT_EQ(q.stable, q.param > pd->at.param) << q.param;
    }
  }
  for (const double side : {+1e-4, -1e-4}) {
    const OrbitPoint o = orbitAt(c.p, once, pd->at.param + side);
    model::Parameters here = c.p;
    here.h = o.param;
    const model::FullModel m(here);
    const Dominant d = dominantMultiplier(m, o.state, o.period);
    // Spans that keep the perturbation linear and well above the 1e-9 by
    // which the fine run's orbit differs from the shooting's.
    const double rate = side < 0.0 ? growthPerPeriod(m, o.state, o.period, 1e-6, 10)
                                   : growthPerPeriod(m, o.state, o.period, 1e-4, 4);
    std::printf("h = %.7f: mu %.6f (continuation) %.6f%+.1gi (simulation), growth %.6f a period\n",
                o.param, o.largestMultiplier(), d.multiplier.real(), d.multiplier.imag(), rate);
    EXPECT_LT(d.multiplier.real(), 0.0);
    EXPECT_NEAR(d.multiplier.imag(), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(d.multiplier), o.largestMultiplier(), 0.01 * o.largestMultiplier());
    EXPECT_EQ(o.stable, side > 0.0);
    EXPECT_EQ(rate > 1.0, side < 0.0) << rate;
    EXPECT_NEAR(rate, o.largestMultiplier(), 0.02 * o.largestMultiplier());
  }

  const OrbitGuess& born = c.starts[0];
  EXPECT_LT(born.param, pd->at.param);
  EXPECT_NEAR(born.param, pd->at.param, 1e-6);
  EXPECT_NEAR(born.period, 2.0 * pd->at.period, 1e-4);
  const OrbitBranch& twice = c.branches[1];
  // Between the first doubling and the second (0.5083402).
  const OrbitPoint o = orbitAt(c.p, twice, pd->at.param - 4e-5);
  EXPECT_TRUE(o.stable);
  model::Parameters here = c.p;
  here.h = o.param;
  const model::FullModel m(here);
  // From 0.95 of the period: it crosses its section at 0.84 of it too
  // (from 0.75 the return time read 38.75 of 46.12).
  const double period = returnTime(m, o.state, o.period, 0.95);
  const double halfway = (flow(m, o.state, 0.5 * o.period) - o.state).norm();
  const Dominant d = dominantMultiplier(m, o.state, o.period);
  // Over one period: the multiplier is small, and a longer run reaches the
  // floor of the two runs' difference.
  const double rate = growthPerPeriod(m, o.state, o.period, 1e-5, 1);
  std::printf(
      "doubled, h = %.7f: period %.10f (shooting) %.10f (simulation), %.3g away half a "
      "period on; |mu| %.6f (continuation) %.6f (simulation), growth %.3f a period\n",
      o.param, o.period, period, halfway, o.largestMultiplier(), std::abs(d.multiplier), rate);
  EXPECT_NEAR(period, o.period, 1e-7);
  EXPECT_GT(halfway, 1e-3);
  EXPECT_NEAR(std::abs(d.multiplier), o.largestMultiplier(), 0.01 * o.largestMultiplier());
  EXPECT_LT(rate, 1.0);
}

// The first doubling (h = 0.5084153 at gamma = 4) followed in gamma, up
// to 4.1 and down to 3.9: at each end, one-parameter continuation in h from
// an orbit 1e-4 above it finds the doubling again, to 1e-6 (no number of
// either end was tuned).
TEST(OrbitLines, ThePeriodDoublingFollowedInGamma) {
  const Cascade c = asymmetricZigzag2Cascade(1);
  const OrbitSpecialPoint* pd = first(c.branches[0], OrbitSpecialType::kPeriodDoubling);
  ASSERT_NE(pd, nullptr) << c.branches[0].stop;
  for (const double to : {4.1, 3.9}) {
    const SpecialLine line = continueOrbitSpecialLine(
        c.p, parameter("h"), parameter("gamma"), OrbitSpecialType::kPeriodDoubling, pd->at.state,
        pd->at.period, pd->at.param, {.to = to});
    EXPECT_EQ(line.name, "period-doubling");
    EXPECT_EQ(line.stop.find("reached"), 0u) << line.stop;
    ASSERT_GE(line.points.size(), 5u);
    EXPECT_NEAR(line.points.back().param2, to, 1e-12);
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      // h rises with gamma.
      EXPECT_GT((line.points[i].param - line.points[i - 1].param) *
                    (line.points[i].param2 - line.points[i - 1].param2),
                0.0);
    }
    std::printf("period-doubling line: h = %.10f at gamma = %.1f (%zu points)\n",
                line.points.back().param, to, line.points.size());
    expectOnTheLine(c.p, parameter("h"), parameter("gamma"), line,
                    OrbitSpecialType::kPeriodDoubling, 1e-4, 1e-6);
  }
}

// The cascade: each doubling's orbits, started at the one before, double
// again further down in h, at intervals that shrink by Feigenbaum's delta =
// 4.6692016 (the universal ratio of a period-doubling cascade, which nothing
// here was tuned to): 4.734 and 4.666 from the first four doublings (0.06 %
// from delta at the second).
TEST(OrbitLines, TheAsymmetricElectricZigzag2DoublingsShrinkByFeigenbaumsDelta) {
  const Cascade c = asymmetricZigzag2Cascade(4);
  std::vector<double> at;
  for (std::size_t k = 0; k < c.branches.size(); ++k) {
    const OrbitBranch& b = c.branches[k];
    const OrbitSpecialPoint* pd = first(b, OrbitSpecialType::kPeriodDoubling);
    ASSERT_NE(pd, nullptr) << b.stop;
    if (k > 0) {
      EXPECT_LT(pd->at.param, at.back());
      // Born with twice the period of the orbit that doubled (a little
      // below it in h, where the doubled period has moved by dT/dh, some
      // -450 on the second branch: 3.5e-5 of it there).
      const OrbitPoint& before = first(c.branches[k - 1], OrbitSpecialType::kPeriodDoubling)->at;
      EXPECT_NEAR(c.starts[k - 1].period, 2.0 * before.period, 1e-4 * before.period);
      // Stable from where it is born to where it doubles.
      for (std::size_t i = 0; i <= pd->after; ++i) {
        EXPECT_TRUE(b.points[i].stable) << b.points[i].param;
      }
    }
    at.push_back(pd->at.param);
    std::printf("period %.9f doubles at h = %.12f\n", pd->at.period, pd->at.param);
  }
  const double first = (at[0] - at[1]) / (at[1] - at[2]);
  const double second = (at[1] - at[2]) / (at[2] - at[3]);
  std::printf("ratios %.6f %.6f\n", first, second);
  EXPECT_NEAR(first, 4.6692016, 0.1);
  EXPECT_NEAR(second, 4.6692016, 0.01);
}

}  // namespace
}  // namespace spp::analysis
