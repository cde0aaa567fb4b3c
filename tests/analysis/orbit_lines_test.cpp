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
#include "model/parameter_list.h"
#include "support/direct_flow.h"
#include "support/orbit_branches.h"
#include "support/parameters.h"

// Special points of branches of cycles followed in two parameters, each
// line checked against one-parameter continuation at its end, and checked
// by direct simulation: the tori and folds of cycles (branch points and
// period doublings have files of their own).
namespace spp::analysis {
namespace {

using test::dominantMultiplier;
using test::expectOnTheLine;
using test::first;
using test::growthPerPeriod;
using test::parameter;
using test::returnTime;
using test::settled;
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
// beyond (below the torus the orbit's period grows, and its branch runs on
// to g = 0.4031, where it stops short of a largest multiplier of 1e6).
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
  // reaches 5e5 within 0.004, and the branch stops short of 1e6.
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
