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

// Branch points of cycles of the mirror-symmetric zigzag-2s, located,
// followed in two parameters, switched at and checked by direct
// simulation; and how a branch of cycles ends where its multiplier grows
// past what shooting resolves.
namespace spp::analysis {
namespace {

using test::BranchPointCase;
using test::Core;
using test::first;
using test::growthPerPeriod;
using test::onlyBranchPoint;
using test::parameter;
using test::returnTime;
using test::settled;
using test::zigzag2Branch;

// Electric zigzag-2 followed down in h loses stability where a real
// multiplier goes through +1 with the branch not turning: a branch point of
// cycles (on the orbit's half-period map a multiplier through -1), not a
// fold (none is flagged). Located at gamma = 3 from two starts, which agree
// to 1e-9 (on the full period's equations, by their bordered determinant,
// they differed by 4.1e-8), and
// at gamma = 4 (the lower end of Fig 9(b)'s zigzag-2, which the scan by
// simulation puts between its grid points 0.48 and 0.51); the stability on
// either side by direct simulation.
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
  auto asymmetry = [&](double at, const Core& u0, double period) {
    model::Parameters here = p;
    here.h = at;
    return test::mirrorMiss(model::FullModel(here), u0, period);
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
  // Where it crosses, linearly between them: 1.87e-6 above the point, as
  // measured (the shooting's RK4 at 200 steps a unit against the direct
  // flow's 2000, and the straight line through a curve).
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
