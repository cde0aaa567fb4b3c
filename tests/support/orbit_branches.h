#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <string_view>

#include "analysis/orbit_continuation.h"
#include "model/parameter_list.h"
#include "support/direct_flow.h"
#include "support/parameters.h"

// What the tests of branches of cycles share: a parameter by its key, a
// branch's first special point of a type, a line's end checked by
// one-parameter continuation, and the electric zigzag-2 branches whose
// branch point of cycles the branch-point and period-doubling tests start
// from.
namespace spp::test {

inline const model::ParameterInfo& parameter(std::string_view key) {
  return *model::findParameter(key);
}

inline const analysis::OrbitSpecialPoint* first(const analysis::OrbitBranch& b,
                                                analysis::OrbitSpecialType type) {
  for (const analysis::OrbitSpecialPoint& s : b.special) {
    if (s.type == type) return &s;
  }
  return nullptr;
}

// The line's end (q, p) is where one-parameter continuation in p at that q
// finds the same special point again, from an orbit `offset` away in p.
inline void expectOnTheLine(const model::Parameters& base, const model::ParameterInfo& p,
                            const model::ParameterInfo& q, const analysis::SpecialLine& line,
                            analysis::OrbitSpecialType type, double offset, double tolerance) {
  const analysis::SpecialLinePoint& end = line.points.back();
  model::Parameters at = base;
  q.of(at) = end.param2;
  p.of(at) = end.param + offset;
  const analysis::OrbitBranch b = analysis::continueOrbit(
      at, p, end.state, end.period, {.to = end.param - offset, .step = 0.002, .maxPoints = 20});
  const analysis::OrbitSpecialPoint* again = first(b, type);
  ASSERT_NE(again, nullptr) << b.stop;
  EXPECT_NEAR(again->at.param, end.param, tolerance);
}

// The electric zigzag-2 (kappa 0.5) at gamma, settled from (vx, vy, sx) at
// h = hStart and followed to hEnd from a period guess.
struct BranchPointCase {
  double gamma, hStart, hEnd, vx, vy, sx, guess;
};

inline const analysis::OrbitSpecialPoint& onlyBranchPoint(const analysis::OrbitBranch& b) {
  EXPECT_EQ(b.special.size(), 1u) << b.stop;
  EXPECT_EQ(first(b, analysis::OrbitSpecialType::kFoldOfCycles), nullptr);
  const analysis::OrbitSpecialPoint* bp = first(b, analysis::OrbitSpecialType::kBranchPoint);
  if (!bp) throw std::runtime_error("no branch point: " + b.stop);
  return *bp;
}

inline analysis::OrbitBranch zigzag2Branch(const BranchPointCase& c) {
  const model::Parameters p = params(c.gamma, 0.5, 0.0, c.hStart);
  return analysis::continueOrbit(p, parameter("h"), settled(p, c.vx, c.vy, c.sx), c.guess,
                                 {.to = c.hEnd, .step = 0.001});
}

}  // namespace spp::test
