#include "pipeline/followed_lines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/analytic.h"
#include "pipeline/sweep_run.h"
#include "scene/input_error.h"
#include "scene/sweep.h"

namespace spp::pipeline {
namespace {

scene::Sweep sweepOf(const std::string& base, const std::string& rest) {
  return scene::parseSweep("base = \"" + base + "\"\n[sweep]\n" + rest,
                           std::string(SPP_SOURCE_DIR) + "/scenes/paper/test.toml");
}

// y on the line at x, by linear interpolation between its points.
double lineAt(const frame::DiagramLine& l, double x) {
  for (std::size_t i = 1; i < l.points.size(); ++i) {
    const frame::Vec2 a = l.points[i - 1], b = l.points[i];
    if ((a.x() - x) * (b.x() - x) <= 0.0 && a.x() != b.x()) {
      return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    }
  }
  return NAN;
}

// The straight fall's Hopf point at kappa = 0.75, found from g = 2.5
// downwards and followed over gamma 2 to 3.2: on Eq. 48's g* everywhere
// (the closed form the continuation knows nothing of), the whole width of
// the diagram, named and coloured as the straight motion's symbol.
TEST(FollowedLines, TheHopfLineOfTheStraightFallIsEq48sGStar) {
  const scene::Sweep sweep = sweepOf(
      "../gravity/circular_drift_kappa075.toml",
      "x = { key = \"model.gamma\", from = 2.0, to = 3.2, steps = 4 }\n"
      "y = { key = \"model.g\", from = 0.0, to = 3.0, steps = 4 }\n"
      "initial = [ { v = [0.1, 0.5], S = [-0.05, 0.0] } ]\n"
      "[[diagram.follow]]\npoint = \"hopf\"\nof = \"straight\"\nat = [2.5, 2.5]\ntoward = 1.0\n");
  const std::vector<frame::DiagramLine> lines = followedLines(sweep);
  ASSERT_EQ(lines.size(), 1u);
  const frame::DiagramLine& l = lines[0];
  EXPECT_EQ(l.name, "hopf");
  EXPECT_EQ(l.label, "straight hopf (continuation)");
  ASSERT_GE(l.points.size(), 10u);
  EXPECT_NEAR(l.points.front().x(), 2.0, 1e-12);
  EXPECT_NEAR(l.points.back().x(), 3.2, 1e-12);
  model::Parameters p = sweep.base.run.parameters;
  for (const frame::Vec2& q : l.points) {
    p.gamma = q.x();
    EXPECT_NEAR(q.y(), analysis::hopfForceGravity(p), 1e-7) << "gamma = " << q.x();
  }
  for (std::size_t i = 1; i < l.points.size(); ++i) {
    EXPECT_GT(l.points[i].x(), l.points[i - 1].x());  // one curve, left to right
  }
}

// The zigzag-1 torus line at kappa = 0.2 (Fig 1(a)'s plane), over gamma 2.8
// to 3.2: at gamma = 3 the point one-parameter continuation finds
// (0.628329341862, OrbitLines), and no grid point of the sweep is zigzag-1
// below it by more than a grid step (zigzag-1 is stable above it only).
TEST(FollowedLines, TheZigzag1TorusLineBoundsZigzag1OnTheGrid) {
  const scene::Sweep sweep = sweepOf(
      "../gravity/zigzag1.toml",
      "x = { key = \"model.gamma\", from = 2.8, to = 3.2, steps = 3 }\n"
      "y = { key = \"model.g\", from = 0.2, to = 1.4, steps = 7 }\n"
      "initial = [ { v = [0.5, 0.1], S = [0.1, 0.0] }, { v = [-0.2, 0.6], S = [-0.3, 0.2] } ]\n"
      "[time]\ntransient = 1500.0\nduration = 500.0\n"
      "[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag-1\"\nat = [3.0, 1.2]\ntoward = 0.3\n");
  const std::vector<frame::DiagramLine> lines = followedLines(sweep);
  ASSERT_EQ(lines.size(), 1u);
  const frame::DiagramLine& l = lines[0];
  EXPECT_EQ(l.name, "torus");
  EXPECT_NEAR(l.points.front().x(), 2.8, 1e-12);
  EXPECT_NEAR(l.points.back().x(), 3.2, 1e-12);
  EXPECT_NEAR(lineAt(l, 3.0), 0.628329341862, 1e-6);
  EXPECT_LT(lineAt(l, 2.8), lineAt(l, 3.2));  // it rises with gamma, as Fig 1(a)'s boundary
  const double step = sweep.y->spacing();
  int zigzag1 = 0;
  for (const SweepPoint& q : runSweep(sweep, {}, {})) {
    if (q.result.motion != analysis::Motion::kZigzag1) continue;
    ++zigzag1;
    EXPECT_GT(q.y, lineAt(l, q.x) - step) << "zigzag-1 at (" << q.x << ", " << q.y << ")";
  }
  EXPECT_GT(zigzag1, 0);
}

// Zigzag-2's two torus lines at kappa = 0.2 (Fig 1(a)'s plane), over gamma
// 3 to 3.4, found from the same start towards either side as the shipped
// fig1a_stability.toml's entries (toward 0.6 and 2.0): at gamma = 3 the two
// tori one-parameter continuation finds on Fig 4's zigzag-2 branch
// (0.885958756547 and 1.48094722503, OrbitLines), and every zigzag-2 point
// of the grid, which reaches below and above the band, inside it to a grid
// step (zigzag-2 is stable inside it only).
TEST(FollowedLines, TheZigzag2TorusLinesBoundZigzag2OnTheGridFromBothSides) {
  const std::string entry =
      "[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag-2\"\n"
      "at = [3.4, 1.3]\n";
  const scene::Sweep sweep = sweepOf(
      "../gravity/zigzag1.toml",
      "x = { key = \"model.gamma\", from = 3.0, to = 3.4, steps = 3 }\n"
      "y = { key = \"model.g\", from = 0.5, to = 2.0, steps = 16 }\n"
      "initial = [ { v = [0.5, 0.1], S = [0.1, 0.0] }, { v = [-0.2, 0.6], S = [-0.3, 0.2] } ]\n"
      "[time]\ntransient = 1500.0\nduration = 500.0\n" +
          entry + "toward = 0.6\n" + entry + "toward = 2.0\n");
  const std::vector<frame::DiagramLine> lines = followedLines(sweep);
  ASSERT_EQ(lines.size(), 2u);
  const frame::DiagramLine &lower = lines[0], &upper = lines[1];
  for (const frame::DiagramLine* l : {&lower, &upper}) {
    EXPECT_EQ(l->name, "torus");
    EXPECT_EQ(l->label, "zigzag-2 torus (continuation)");
    EXPECT_NEAR(l->points.front().x(), 3.0, 1e-12);
    EXPECT_NEAR(l->points.back().x(), 3.4, 1e-12);
  }
  EXPECT_NEAR(lineAt(lower, 3.0), 0.885958756547, 1e-6);
  EXPECT_NEAR(lineAt(upper, 3.0), 1.48094722503, 1e-6);
  EXPECT_LT(lineAt(lower, 3.0), lineAt(lower, 3.4));  // both rise with gamma
  EXPECT_LT(lineAt(upper, 3.0), lineAt(upper, 3.4));
  const double step = sweep.y->spacing();
  int zigzag2 = 0;
  for (const SweepPoint& q : runSweep(sweep, {}, {})) {
    if (q.result.motion != analysis::Motion::kZigzag2) continue;
    ++zigzag2;
    EXPECT_GT(q.y, lineAt(lower, q.x) - step) << "zigzag-2 at (" << q.x << ", " << q.y << ")";
    EXPECT_LT(q.y, lineAt(upper, q.x) + step) << "zigzag-2 at (" << q.x << ", " << q.y << ")";
  }
  EXPECT_GT(zigzag2, 0);
}

// The electric zigzag-2's fold-of-cycles and branch-point lines at kappa =
// 0.5 (Fig 6's plane, the shipped fig6_zigzag2_stability.toml's entries),
// over gamma 3.6 to 4: at gamma = 4 the fold and the branch point of cycles
// one-parameter continuation finds (0.804949433392 and 0.5087685,
// OrbitLines), both rising with gamma, and every zigzag-2 point of the grid,
// which reaches below and above the band, between them to a grid step
// (zigzag-2 is stable there only: below the branch point the grid's states
// find circular, above the fold zigzag-1).
TEST(FollowedLines, TheZigzag2FoldOfCyclesAndBranchPointLinesBoundZigzag2OnTheGrid) {
  const std::string entry = "[[diagram.follow]]\nof = \"zigzag-2\"\nat = [4.0, 0.7]\n";
  const scene::Sweep sweep = sweepOf(
      "../electric/zigzag1.toml",
      "x = { key = \"model.gamma\", from = 3.6, to = 4.0, steps = 3 }\n"
      "y = { key = \"model.h\", from = 0.3, to = 1.0, steps = 15 }\n"
      "initial = [ { v = [0.5, 0.1], S = [0.1, 0.0] }, { v = [-0.2, 0.6], S = [-0.3, 0.2] } ]\n"
      "[time]\ntransient = 1500.0\nduration = 500.0\n" +
          entry + "point = \"fold-of-cycles\"\ntoward = 0.9\n" + entry +
          "point = \"branch-point\"\ntoward = 0.3\n");
  const std::vector<frame::DiagramLine> lines = followedLines(sweep);
  ASSERT_EQ(lines.size(), 2u);
  const frame::DiagramLine &fold = lines[0], &branch = lines[1];
  EXPECT_EQ(fold.name, "fold-of-cycles");
  EXPECT_EQ(branch.name, "branch-point");
  EXPECT_EQ(branch.label, "zigzag-2 branch-point (continuation)");
  EXPECT_FALSE(fold.dotted);
  EXPECT_TRUE(branch.dotted);  // told apart from the fold's line in the same colour
  for (const frame::DiagramLine* l : {&fold, &branch}) {
    // Across the whole width: at its ends, or a step beyond where the point
    // at the end does not converge.
    EXPECT_LE(l->points.front().x(), 3.6 + 1e-12);
    EXPECT_GT(l->points.front().x(), 3.6 - 0.01);
    EXPECT_NEAR(l->points.back().x(), 4.0, 1e-12);
    EXPECT_LT(lineAt(*l, 3.6), lineAt(*l, 4.0));
  }
  EXPECT_NEAR(lineAt(fold, 4.0), 0.804949433392, 1e-6);
  EXPECT_NEAR(lineAt(branch, 4.0), 0.5087685, 1e-6);
  const double step = sweep.y->spacing();
  int zigzag2 = 0, below = 0;
  for (const SweepPoint& q : runSweep(sweep, {}, {})) {
    if (q.y < lineAt(branch, q.x) - step && q.result.motion == analysis::Motion::kCircular) {
      ++below;
    }
    if (q.result.motion != analysis::Motion::kZigzag2) continue;
    ++zigzag2;
    EXPECT_GT(q.y, lineAt(branch, q.x) - step) << "zigzag-2 at (" << q.x << ", " << q.y << ")";
    EXPECT_LT(q.y, lineAt(fold, q.x) + step) << "zigzag-2 at (" << q.x << ", " << q.y << ")";
  }
  EXPECT_GT(zigzag2, 0);
  EXPECT_GT(below, 0);  // circular, a step and more below the branch point
}

// A start that the sweep's states do not reach, a branch without the point
// asked for, and a branch point asked of equilibria: one error each, at the
// entry's key, naming what is there.
TEST(FollowedLines, AMotionNotReachedOrAPointNotOnItsBranchIsAnInputError) {
  const std::string grid =
      "x = { key = \"model.gamma\", from = 2.0, to = 3.2, steps = 4 }\n"
      "y = { key = \"model.g\", from = 0.0, to = 3.0, steps = 4 }\n"
      "initial = [ { v = [0.1, 0.5], S = [-0.05, 0.0] } ]\n";
  try {
    followedLines(sweepOf("../gravity/circular_drift_kappa075.toml",
                          grid + "[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag-2\"\n"
                                 "at = [2.5, 2.5]\ntoward = 1.0\n"));
    FAIL() << "zigzag-2 found";
  } catch (const scene::InputError& e) {
    EXPECT_EQ(e.key(), "diagram.follow[0].of");
    EXPECT_EQ(e.where().line, 8);
    EXPECT_NE(e.message().find("no initial state of the sweep reaches zigzag-2"), std::string::npos)
        << e.message();
    EXPECT_EQ(e.message(),
              "no initial state of the sweep reaches zigzag-2 at model.gamma = 2.5, model.g = "
              "2.5; they reach straight");
  }
  try {
    followedLines(sweepOf("../gravity/circular_drift_kappa075.toml",
                          grid + "[[diagram.follow]]\npoint = \"fold\"\nof = \"straight\"\n"
                                 "at = [2.5, 2.5]\ntoward = 2.0\n"));
    FAIL() << "a fold found";
  } catch (const scene::InputError& e) {
    EXPECT_EQ(e.key(), "diagram.follow[0].point");
    EXPECT_EQ(e.message(),
              "the straight branch from model.g = 2.5 towards 2 has no fold point (it reached g "
              "= 2)");
  }
  try {
    followedLines(sweepOf("../gravity/circular_drift_kappa075.toml",
                          grid + "[[diagram.follow]]\npoint = \"branch-point\"\nof = \"straight\"\n"
                                 "at = [2.5, 2.5]\ntoward = 2.0\n"));
    FAIL() << "a branch point of equilibria followed";
  } catch (const scene::InputError& e) {
    EXPECT_EQ(e.key(), "diagram.follow[0].point");
    EXPECT_EQ(e.message(),
              "a branch point is followed on a branch of periodic orbits; straight is a branch of "
              "equilibria");
  }
}

}  // namespace
}  // namespace spp::pipeline
