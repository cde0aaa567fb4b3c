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

// The period-doubling cascade of the asymmetric electric zigzag-2: located,
// checked by direct simulation, followed in two parameters, and its
// intervals against Feigenbaum's delta.
namespace spp::analysis {
namespace {

using test::Dominant;
using test::dominantMultiplier;
using test::expectOnTheLine;
using test::first;
using test::flow;
using test::growthPerPeriod;
using test::onlyBranchPoint;
using test::parameter;
using test::returnTime;
using test::zigzag2Branch;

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
