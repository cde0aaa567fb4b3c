#include "pipeline/reduced_lines.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include "analysis/analytic.h"
#include "analysis/phase_fixed_points.h"
#include "analysis/saddle_loop.h"
#include "model/angles.h"
#include "pipeline/classify_run.h"
#include "scene/overrides.h"
#include "scene/sweep.h"
#include "simulation/run.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;

const std::string kPaper = std::string(SPP_SOURCE_DIR) + "/scenes/paper/";

// A sweep written here; its base is looked up from scenes/paper/.
scene::Sweep sweepOf(const std::string& base, const std::string& axes) {
  return scene::parseSweep("base = \"" + base + "\"\n[sweep]\n" + axes, kPaper + "test.toml");
}

// A column of one shipped sweep: its y rows as shipped, x at gamma alone.
scene::Sweep shippedColumn(const std::string& file, double gamma) {
  const std::string g = std::to_string(gamma);
  return scene::loadSweep(kPaper + file,
                          {scene::parseOverride("sweep.x={ key = \"model.gamma\", from = " + g +
                                                ", to = " + g + ", steps = 1 }")});
}

const std::string kGravity = "../gravity/circular_drift_kappa075.toml";  // kappa 0.75
const std::string kElectric = "../electric/zigzag1.toml";                // kappa 0.5

// The motion of the reduced equations from the first fixed start alone, in
// one run with a window of 2000 (four returns of a period up to 500): a check
// independent of the line's search.
Motion classifyAt(const scene::Sweep& sweep, int i, double y) {
  simulation::RunSpec run = reducedRunAt(sweep, i, y);
  run.initial = reducedInitialStates().front();
  run.time = {1500.0, 2000.0};
  return classifyRun(run).motion;
}

// Whether the unstable manifold of the reduced equations' saddle winds in
// phi: started 1e-7 from the saddle along its unstable eigenvector, phi
// turned more than twice over [300, 500]. Below a saddle connection it winds
// onto the circling orbit, above it swings back: the homoclinic orbit itself,
// found from the fixed points, the linearisation and plain integration,
// without the classifier or the line's search.
bool unstableManifoldWinds(const model::Parameters& p) {
  const model::ReducedModel model(p);
  for (const analysis::PhaseFixedPoint& f : analysis::findPhaseFixedPoints(model, 16, 8)) {
    if (f.stability != analysis::Stability::kSaddle) continue;
    const Eigen::EigenSolver<Eigen::Matrix2d> eigen(f.jacobian);
    const int u = eigen.eigenvalues()[0].real() > 0 ? 0 : 1;
    const Eigen::Vector2d e = eigen.eigenvectors().col(u).real().normalized();
    simulation::RunSpec run;
    run.equations = simulation::Equations::kReduced;
    run.parameters = p;
    run.initial.phi = f.phi + 1e-7 * e[0];
    run.initial.psi = f.psi + 1e-7 * e[1];
    run.time = {300.0, 200.0};
    bool first = true;
    double previous = 0, turned = 0;
    simulation::run(run, 0.05,
                    {[&](const simulation::Sample& s) {
                       if (!first) turned += std::remainder(s.polar.phi - previous, model::kTwoPi);
                       first = false;
                       previous = s.polar.phi;
                     },
                     {}});
    return std::abs(turned) > 2.0 * model::kTwoPi;
  }
  ADD_FAILURE() << "no saddle at gamma " << p.gamma << ", g " << p.g << ", h " << p.h;
  return false;
}

// Where the saddle's unstable manifold stops winding as `strength` grows
// within [lo, hi], bisected to 1e-9.
double saddleConnection(model::Parameters p, double model::Parameters::*strength, double lo,
                        double hi) {
  p.*strength = lo;
  EXPECT_TRUE(unstableManifoldWinds(p));
  p.*strength = hi;
  EXPECT_FALSE(unstableManifoldWinds(p));
  while (hi - lo > 1e-9) {
    p.*strength = 0.5 * (lo + hi);
    (unstableManifoldWinds(p) ? lo : hi) = p.*strength;
  }
  return 0.5 * (lo + hi);
}

// Fig 10: the saddle-homoclinic bifurcation of the reduced equations at
// gamma 3, kappa 0.75 lies between g = 0.245132 (circular-drift) and 0.245133
// (zigzag-1). Rows 0.2 (circular-drift), 0.25, 0.3 (zigzag-1).
TEST(ReducedLines, SaddleHomoclinicLinePassesThroughFig10sPoint) {
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
              "y = { key = \"model.g\", from = 0.2, to = 0.3, steps = 3 }\n");
  const ComputedLine coarse =
      reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 1e-4, 2, "coarse");
  ASSERT_EQ(coarse.points.size(), 1u);
  EXPECT_EQ(coarse.points[0].x(), 3.0);
  EXPECT_NEAR(coarse.points[0].y(), 0.24513, 1e-4);

  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  EXPECT_EQ(line.name, "saddle-homoclinic");
  ASSERT_EQ(line.points.size(), 1u);
  EXPECT_GT(line.points[0].y(), 0.245132);
  EXPECT_LT(line.points[0].y(), 0.245133);
}

// The shipped Fig 1(b) sweep asks for the line, and its column gamma = 3
// (rows g = 0, 0.1, ..., 3 as shipped) gives the paper's threshold.
TEST(ReducedLines, ShippedFig1bSweepGivesFig10sThresholdAtGamma3) {
  const scene::Sweep sweep = shippedColumn("fig1b_gravity_kappa075.toml", 3.0);
  ASSERT_EQ(sweep.lines, std::vector<scene::ReducedLine>{scene::ReducedLine::kSaddleHomoclinic});
  ASSERT_EQ(sweep.y->steps, 31);
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  ASSERT_EQ(line.points.size(), 1u);
  EXPECT_NEAR(line.points[0].y(), 0.24513, 1e-4);
  EXPECT_GT(line.points[0].y(), 0.245132);
  EXPECT_LT(line.points[0].y(), 0.245133);
}

// The line is the saddle connection: where the saddle's unstable manifold
// stops winding, found without the classifier, agrees to 1e-6 at gamma 3 of
// Fig 1(b) and, at another kappa (0.2, Fig 1(a)) and another column (gamma
// 1.5), at quite another g (0.44). (At kappa 0.2 the saddle itself is gone
// above g = 4.5 (gamma / 6.75)^1.5, where moving up against the force has no
// speed: 0.47 at gamma 1.5, and below the line from gamma 2.1 on.)
TEST(ReducedLines, SaddleHomoclinicLineIsWhereTheSaddlesManifoldStopsWinding) {
  struct Case {
    const char* file;
    double gamma, lo, hi;
  };
  for (const Case& c : {Case{"fig1b_gravity_kappa075.toml", 3.0, 0.2, 0.3},
                        Case{"fig1a_gravity_kappa02.toml", 1.5, 0.4, 0.46}}) {
    const scene::Sweep sweep = shippedColumn(c.file, c.gamma);
    const double line = saddleHomoclinicLine(sweep, 2).points.at(0).y();
    const double connection =
        saddleConnection(sweep.runAt(0, 0, 0).parameters, &model::Parameters::g, c.lo, c.hi);
    // The bisected change, pinned to the saddle loop's zero (saddle_loop.h).
    EXPECT_NEAR(line, connection, 1e-8) << c.file << " at gamma " << c.gamma;
  }
}

// Past a chain's first column the line follows the saddle loop (its split's
// zero, extrapolated from column to column) rather than bisecting: at
// gamma = 1.7 and 2.3 of a chain from 1.6 (kappa 0.75, not the shipped
// columns' spacing) each point is the manifold's connection to 1e-8, and
// every column after the first was followed so. Without loops the same
// columns are bisected (the first from the bottom row, the others in
// brackets about the course), within 1.5e-6 of it (1.25e-6 off at gamma =
// 1.7, g = 0.017, measured: the orbits there take longer than the
// classifying runs to settle).
TEST(ReducedLines, SaddleHomoclinicLineFollowsTheLoopAlongAChain) {
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 1.6, to = 2.3, steps = 8 }\n"
              "y = { key = \"model.g\", from = 0.0, to = 0.3, steps = 7 }\n");
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  const ComputedLine bisected =
      reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 1e-6, 2, "bisected");
  ASSERT_EQ(line.points.size(), 8u);
  ASSERT_EQ(line.foundBy.size(), 8u);
  EXPECT_EQ(line.foundBy[0], FoundBy::kSearchedLoop);
  for (int i = 1; i < 8; ++i) EXPECT_EQ(line.foundBy[i], FoundBy::kLoop) << i;
  EXPECT_EQ(bisected.foundBy[0], FoundBy::kSearch);
  for (const auto& [i, lo, hi] : {std::tuple{1, 0.0165, 0.0175}, std::tuple{7, 0.095, 0.11}}) {
    const double connection =
        saddleConnection(sweep.runAt(i, 0, 0).parameters, &model::Parameters::g, lo, hi);
    EXPECT_NEAR(line.points[i].y(), connection, 1e-8) << "gamma " << line.points[i].x();
  }
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(line.points[i].y(), bisected.points[i].y(), 1.5e-6)
        << "gamma " << line.points[i].x();
  }
}

// The same along kappa at gamma = 3, where no setting was chosen: the line
// enters the grid (g <= 0.5) at kappa = 0.6, and the loop followed from
// there lies on the manifold's connection to 1e-8 at 0.65 and 0.8.
TEST(ReducedLines, SaddleHomoclinicLineFollowsTheLoopInKappa) {
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.kappa\", from = 0.5, to = 0.85, steps = 8 }\n"
              "y = { key = \"model.g\", from = 0.0, to = 0.5, steps = 6 }\n");
  ASSERT_EQ(sweep.runAt(0, 0, 0).parameters.gamma, 3.0);
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  EXPECT_FALSE(std::isfinite(line.points[1].y()));
  EXPECT_EQ(line.foundBy[2], FoundBy::kSearchedLoop);
  for (int i = 3; i < 8; ++i) EXPECT_EQ(line.foundBy[i], FoundBy::kLoop) << i;
  for (const int i : {3, 6}) {
    const double y = line.points[i].y();
    const double connection = saddleConnection(sweep.runAt(i, 0, 0).parameters,
                                               &model::Parameters::g, y - 1e-3, y + 1e-3);
    EXPECT_NEAR(y, connection, 1e-8) << "kappa " << line.points[i].x();
  }
}

// At kappa 0.2 the saddle is gone below the line from gamma 2.1 on: the
// loop is lost there and the chain bisects again (in brackets about the
// course), so the columns beyond agree with the line without loops to its
// tolerance; the first is the manifold's connection.
TEST(ReducedLines, SaddleHomoclinicLineBisectsWhereTheLoopIsLost) {
  const scene::Sweep sweep =
      sweepOf("../gravity/zigzag1.toml",
              "x = { key = \"model.gamma\", from = 1.9, to = 2.6, steps = 8 }\n"
              "y = { key = \"model.g\", from = 0.5, to = 1.2, steps = 8 }\n");
  ASSERT_EQ(sweep.runAt(0, 0, 0).parameters.kappa, 0.2);
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  const ComputedLine bisected =
      reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 1e-6, 2, "bisected");
  EXPECT_EQ(line.foundBy[0], FoundBy::kSearchedLoop);
  for (int i = 3; i < 8; ++i) EXPECT_NE(line.foundBy[i], FoundBy::kLoop) << i;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(std::isfinite(line.points[i].y())) << i;
    EXPECT_NEAR(line.points[i].y(), bisected.points[i].y(), 1e-6) << "gamma " << line.points[i].x();
  }
  // (The saddle itself is gone above g = 4.5 (gamma / 6.75)^1.5 = 0.672.)
  const double connection =
      saddleConnection(sweep.runAt(0, 0, 0).parameters, &model::Parameters::g, 0.64, 0.67);
  EXPECT_NEAR(line.points[0].y(), connection, 1e-8);
  // gamma = 2.5 has no saddle near the line at all.
  model::Parameters at = sweep.runAt(6, 0, 0).parameters;
  at.g = line.points[6].y();
  for (const analysis::PhaseFixedPoint& f :
       analysis::findPhaseFixedPoints(model::ReducedModel(at), 16, 8)) {
    EXPECT_NE(f.stability, analysis::Stability::kSaddle) << f.phi << ", " << f.psi;
  }
}

// Where the loop is lost the line is steep (0.072 a column at gamma = 2.7,
// kappa 0.2): the chain's second column, extrapolated from one point, needs
// its bracket widened four times (three reached 0.064, and every column to
// the chain's end was searched from the bottom row). Each point against its
// column searched alone.
TEST(ReducedLines, ASteepLineIsBracketedAlongItsChain) {
  const std::string rows = "y = { key = \"model.g\", from = 1.0, to = 1.8, steps = 9 }\n";
  const scene::Sweep sweep =
      sweepOf("../gravity/zigzag1.toml",
              "x = { key = \"model.gamma\", from = 2.7, to = 3.4, steps = 8 }\n" + rows);
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  EXPECT_EQ(line.foundBy[0], FoundBy::kSearch);
  for (int i = 1; i < 8; ++i) {
    EXPECT_EQ(line.foundBy[i], FoundBy::kBracket) << "gamma " << line.points[i].x();
    const std::string g = std::to_string(sweep.x.value(i));
    const scene::Sweep column =
        sweepOf("../gravity/zigzag1.toml", "x = { key = \"model.gamma\", from = " + g +
                                               ", to = " + g + ", steps = 1 }\n" + rows);
    const ComputedLine alone = saddleHomoclinicLine(column, 1);
    ASSERT_EQ(alone.foundBy[0], FoundBy::kSearch);
    ASSERT_TRUE(std::isfinite(alone.points[0].y()));
    EXPECT_NEAR(line.points[i].y(), alone.points[0].y(), 1e-6) << "gamma " << g;
  }
  EXPECT_GT(line.points[1].y() - line.points[0].y(), 0.064);
}

// Why the circular / zigzag-1 line does not follow loops: at gamma = 1.4
// (kappa 0.5) the saddles' loop, where zigzag-1 appears, lies 8.7e-6 below
// where the circular orbit ends, which is the line: between them the first
// fixed start already ends in zigzag-1 (the line's search follows the
// circular branch up to its end).
TEST(ReducedLines, TheElectricLoopLiesBelowTheCircularZigzag1Line) {
  const scene::Sweep sweep =
      sweepOf(kElectric,
              "x = { key = \"model.gamma\", from = 1.4, to = 1.4, steps = 1 }\n"
              "y = { key = \"model.h\", from = 0.1, to = 0.2, steps = 2 }\n");
  const ComputedLine line = circularZigzagLine(sweep, 2);
  ASSERT_EQ(line.foundBy.at(0), FoundBy::kSearch);
  const double h = line.points[0].y();
  analysis::SaddleLoop loop{.saddle = {model::kPi / 2.0, model::kPi / 2.0}, .winding = 1};
  const auto zero = analysis::saddleLoopZero(sweep.runAt(0, 0, 0).parameters, &model::Parameters::h,
                                             h, 1e-6, loop, 1e-12);
  ASSERT_TRUE(zero);
  EXPECT_GT(h - *zero, 5e-6);
  EXPECT_LT(h - *zero, 1.2e-5);
  EXPECT_EQ(classifyAt(sweep, 0, 0.5 * (h + *zero)), Motion::kZigzag1);
}

// gamma 1 < gamma_c = 1.5: no circular-drift at any g, no point; the column
// still holds its place (x, NaN), breaking the line.
TEST(ReducedLines, NoPointBelowGammaC) {
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 1.0, to = 1.0, steps = 1 }\n"
              "y = { key = \"model.g\", from = 0.1, to = 0.3, steps = 3 }\n");
  ASSERT_LT(1.0, analysis::gammaC(sweep.runAt(0, 0, 0).parameters));
  const ComputedLine line = saddleHomoclinicLine(sweep, 2);
  ASSERT_EQ(line.points.size(), 1u);
  EXPECT_EQ(line.points[0].x(), 1.0);
  EXPECT_TRUE(std::isnan(line.points[0].y()));
}

// Circular-drift on every row (gamma 3, g 0.1 ... 0.2), and zigzag-1 on every
// row (0.3 ... 0.4): no change, no point.
TEST(ReducedLines, NoPointWhereTheMotionDoesNotChange) {
  for (const char* rows : {"from = 0.1, to = 0.2", "from = 0.3, to = 0.4"}) {
    const scene::Sweep sweep =
        sweepOf(kGravity, std::string("x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = "
                                      "1 }\ny = { key = \"model.g\", ") +
                              rows + ", steps = 2 }\n");
    const ComputedLine line = saddleHomoclinicLine(sweep, 2);
    ASSERT_EQ(line.points.size(), 1u) << rows;
    EXPECT_TRUE(std::isnan(line.points[0].y())) << rows << ": " << line.points[0].y();
  }
}

// A y axis that runs downwards is searched upwards all the same.
TEST(ReducedLines, ADescendingAxisGivesTheSamePoint) {
  const scene::Sweep up = sweepOf(kGravity,
                                  "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
                                  "y = { key = \"model.g\", from = 0.2, to = 0.3, steps = 2 }\n");
  const scene::Sweep down =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
              "y = { key = \"model.g\", from = 0.3, to = 0.2, steps = 2 }\n");
  EXPECT_EQ(saddleHomoclinicLine(down, 1).points.at(0).y(),
            saddleHomoclinicLine(up, 1).points.at(0).y());
}

// gamma 1.6, just above gamma_c: the row g = 0 is circular and g = 0.1
// zigzag-1; circular-drift lives only for 0 < g < 0.0076 between them and is
// still found, with the zigzag-1 period there past 200.
TEST(ReducedLines, FindsCircularDriftNarrowerThanARow) {
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 1.6, to = 1.6, steps = 1 }\n"
              "y = { key = \"model.g\", from = 0.0, to = 0.1, steps = 2 }\n");
  ASSERT_EQ(classifyAt(sweep, 0, 0.0), Motion::kCircular);
  const ComputedLine line =
      reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 1e-5, 2, "narrow");
  ASSERT_EQ(line.points.size(), 1u);
  const double g = line.points[0].y();
  ASSERT_TRUE(std::isfinite(g));
  EXPECT_EQ(classifyAt(sweep, 0, g - 1e-4), Motion::kCircularDrift) << g;
  EXPECT_EQ(classifyAt(sweep, 0, g + 1e-4), Motion::kZigzag1) << g;
}

// Fig 6's plane (electric-like force, kappa 0.5) at gamma 3: circular at
// h = 0.6, zigzag-1 at 0.7; between them the circular / zigzag-1 line, with
// circular just under it and zigzag-1 just over it from one long run.
// Independently, the saddles' unstable manifolds stop winding there: zigzag-1
// is born at that connection, and the circular orbit outlives it by less
// than 1e-6 (it ends where the line is drawn: where circular stops
// existing).
TEST(ReducedLines, CircularZigzagLineOfTheElectricForce) {
  const scene::Sweep sweep =
      sweepOf(kElectric,
              "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
              "y = { key = \"model.h\", from = 0.6, to = 0.7, steps = 2 }\n");
  const ComputedLine line = circularZigzagLine(sweep, 2);
  EXPECT_EQ(line.name, "circular-zigzag1");
  ASSERT_EQ(line.points.size(), 1u);
  const double h = line.points[0].y();
  ASSERT_TRUE(std::isfinite(h));
  EXPECT_GT(h, 0.6);
  EXPECT_LT(h, 0.7);
  EXPECT_EQ(classifyAt(sweep, 0, h - 1e-5), Motion::kCircular) << h;
  EXPECT_EQ(classifyAt(sweep, 0, h + 1e-5), Motion::kZigzag1) << h;
  const double connection =
      saddleConnection(sweep.runAt(0, 0, 0).parameters, &model::Parameters::h, 0.6, 0.7);
  EXPECT_GE(h, connection - 5e-7);
  EXPECT_LE(h, connection + 1e-6);
}

// The shipped Fig 6 sweep asks for it; Fig 1(a) and 1(b) for the other.
TEST(ReducedLines, ShippedDiagramSweepsAskForTheirLines) {
  using scene::ReducedLine;
  EXPECT_EQ(scene::loadSweep(kPaper + "fig6_electric_kappa05.toml").lines,
            std::vector<ReducedLine>{ReducedLine::kCircularZigzag1});
  EXPECT_EQ(scene::loadSweep(kPaper + "fig1a_gravity_kappa02.toml").lines,
            std::vector<ReducedLine>{ReducedLine::kSaddleHomoclinic});
}

TEST(ReducedLines, NeedsTwoAxesAndAPositiveTolerance) {
  const scene::Sweep scan =
      sweepOf(kGravity, "x = { key = \"model.g\", from = 0.1, to = 0.2, steps = 2 }\n");
  EXPECT_THROW(saddleHomoclinicLine(scan, 1), std::invalid_argument);
  const scene::Sweep sweep =
      sweepOf(kGravity,
              "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
              "y = { key = \"model.g\", from = 0.1, to = 0.2, steps = 2 }\n");
  EXPECT_THROW(
      reducedTransitionLine(sweep, Motion::kCircularDrift, Motion::kZigzag1, 0.0, 1, "zero"),
      std::invalid_argument);
}

}  // namespace
}  // namespace spp::pipeline
