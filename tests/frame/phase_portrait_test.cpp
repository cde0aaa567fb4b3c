#include "frame/phase_portrait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "model/angles.h"
#include "support/frame_shapes.h"

namespace spp::frame {
namespace {

using model::kPi;
using model::kTwoPi;

using test::shapesOf;

TEST(PhasePortrait, CurvesAreBrokenWhereTheyWrap) {
  // phi winds through 2 pi once; psi stays inside.
  std::vector<Vec2> points;
  for (int i = 0; i <= 100; ++i) points.emplace_back(5.0 + 0.03 * i, 1.0 + 0.001 * i);
  const auto pieces = foldOntoTorus(points);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& piece : pieces) {
    for (std::size_t i = 1; i < piece.size(); ++i) {
      EXPECT_LT(std::abs(piece[i].x() - piece[i - 1].x()), 0.1) << "no segment across the plot";
    }
    for (const Vec2& p : piece) {
      EXPECT_GE(p.x(), 0.0);
      EXPECT_LT(p.x(), kTwoPi);
    }
  }
  // psi wraps at pi.
  EXPECT_EQ(foldOntoTorus({{1.0, 3.1}, {1.0, 3.2}, {1.0, 3.3}}).size(), 1u)
      << "3.2, 3.3 -> 0.06, 0.16";
  EXPECT_EQ(foldOntoTorus({{1.0, 3.1}, {1.0, 3.13}, {1.0, 3.16}, {1.0, 3.19}}).size(), 2u);
}

// An attractor carries arrowheads the way it runs: on a loop traced three
// times, each arrow once (not three times), every one along the motion; the
// same loop run backwards has them all reversed.
TEST(PhasePortrait, AttractorsCarryArrowsTheWayTheyRun) {
  auto arrowsOf = [](double sense) {
    PhasePortrait p;
    std::vector<Vec2> loop;
    for (int i = 0; i <= 3000; ++i) {
      const double a = sense * kTwoPi * i / 1000.0;
      loop.emplace_back(kPi + 1.5 * std::cos(a), 0.5 * kPi + 0.8 * std::sin(a));
    }
    p.curves.push_back({loop, curveColor(0), "zigzag-1", 2});
    p.directionField = false;
    Frame f;
    f.width = 1600;
    f.height = 1200;
    describePhasePortrait(p, {0, 0, 1600, 1200}, Typesetting{2.0}, f);
    std::vector<std::pair<Vec2, Vec2>> out;  // (where, which way), in the plot's (phi, psi)
    for (const Arrow* a : shapesOf<Arrow>(f.views.front())) {
      out.push_back({0.5 * (a->from + a->to), (a->to - a->from).normalized()});
    }
    return out;
  };
  const auto forward = arrowsOf(1.0), backward = arrowsOf(-1.0);
  ASSERT_GE(forward.size(), 2u);
  EXPECT_LE(forward.size(), 8u) << "one set of arrows, not one a lap";
  ASSERT_EQ(backward.size(), forward.size());
  for (const auto& [at, d] : forward) {
    // Counter-clockwise about (pi, pi/2): the tangent is the radius turned by +90 degrees.
    const Vec2 r = at - Vec2(kPi, 0.5 * kPi);
    EXPECT_GT(d.dot(Vec2(-r.y() / 0.8, r.x() / 1.5)), 0.0) << at.transpose();
  }
  for (const auto& [at, d] : backward) {
    const Vec2 r = at - Vec2(kPi, 0.5 * kPi);
    EXPECT_LT(d.dot(Vec2(-r.y() / 0.8, r.x() / 1.5)), 0.0) << at.transpose();
  }
}

TEST(PhasePortrait, AxesTicksLabelsAndMarks) {
  PhasePortrait p;
  p.title = "zigzag";
  p.curves.push_back({{{1.0, 1.0}, {2.0, 1.5}, {3.0, 1.2}}, curveColor(0), "", 2});
  analysis::PhaseFixedPoint saddle, stable, unstable;
  saddle.phi = kPi / 2;
  saddle.psi = kPi / 2;
  saddle.stability = analysis::Stability::kSaddle;
  stable.phi = 3 * kPi / 2;
  stable.psi = kPi / 2;
  stable.stability = analysis::Stability::kStable;
  unstable.phi = 0.0;  // on the edge: drawn at phi = 0 and at phi = 2 pi
  unstable.psi = kPi / 2;
  unstable.stability = analysis::Stability::kUnstable;
  p.fixedPoints = {saddle, stable, unstable};
  p.directionField = false;
  p.aspect = 2;  // phi and psi at one scale
  Frame f;
  f.width = 1600;
  f.height = 1200;
  describePhasePortrait(p, {0, 0, 1600, 1200}, Typesetting{2.0}, f);
  ASSERT_EQ(f.views.size(), 3u) << "the plot, the marks over its edges, its ticks";
  const Camera& c = f.views[0].camera;
  // One scale on both axes: the plot is twice as wide as high.
  EXPECT_NEAR(c.viewport.width, 2 * c.viewport.height, 1e-9);
  const Vec2 origin = c.toPixels({0, 0}), corner = c.toPixels({kTwoPi, kPi});
  EXPECT_NEAR(origin.x(), c.viewport.x, 1e-9);
  EXPECT_NEAR(origin.y(), c.viewport.y + c.viewport.height, 1e-9) << "psi up";
  EXPECT_NEAR(corner.x(), c.viewport.x + c.viewport.width, 1e-9);

  // Fixed points are drawn whole over the plot's frame: in a view of the
  // same map over the whole panel.
  const Camera& marks = f.views[1].camera;
  EXPECT_NEAR(marks.toPixels({1.0, 2.0}).x(), c.toPixels({1.0, 2.0}).x(), 1e-9);
  EXPECT_NEAR(marks.toPixels({1.0, 2.0}).y(), c.toPixels({1.0, 2.0}).y(), 1e-9);
  EXPECT_EQ(marks.viewport.width, 1600.0);
  const auto markers = shapesOf<Marker>(f.views[1]);
  ASSERT_EQ(markers.size(), 4u);
  EXPECT_EQ(markers[0]->kind, Marker::Kind::kCross);
  EXPECT_EQ(markers[1]->kind, Marker::Kind::kFilledSquare);
  EXPECT_EQ(markers[2]->kind, Marker::Kind::kOpenCircle);
  EXPECT_EQ(markers[3]->center.x(), kTwoPi);

  std::vector<std::string> texts;
  for (const Label& l : f.labels) texts.push_back(l.text);
  for (const char* expected :
       {"0", "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0", "\u03c6", "\u03c8", "zigzag"}) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), expected), texts.end()) << expected;
  }
  EXPECT_EQ(shapesOf<Polyline>(f.views[2]).size(), 5u + 3u) << "ticks at k pi / 2";
  // The legend names the three kinds of fixed point shown.
  for (const char* kind : {"stable", "unstable", "saddle"}) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), kind), texts.end()) << kind;
  }
  double smallest = 1e9;
  for (const Label& l : f.labels) smallest = std::min(smallest, l.sizePx);
  EXPECT_GE(smallest, 14.0) << "at scale 1";
}

TEST(PhasePortrait, TheLegendListsOnlyTheKindsOfFixedPointShown) {
  PhasePortrait p;
  analysis::PhaseFixedPoint saddle;
  saddle.phi = 1.0;
  saddle.psi = 1.0;
  saddle.stability = analysis::Stability::kSaddle;
  p.fixedPoints = {saddle};
  Frame f;
  describePhasePortrait(p, {0, 0, 800, 600}, Typesetting{2.0}, f);
  std::vector<std::string> texts;
  for (const Label& l : f.labels) texts.push_back(l.text);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "saddle"), texts.end());
  EXPECT_EQ(std::find(texts.begin(), texts.end(), "stable"), texts.end());
  EXPECT_EQ(std::find(texts.begin(), texts.end(), "unstable"), texts.end());
}

TEST(PhasePortrait, FillsItsPanelUnlessAnAspectIsAskedAndScalesItsType) {
  PhasePortrait p;
  p.title = "t";
  Frame wide, tall, fixed, twice;
  describePhasePortrait(p, {0, 0, 1200, 500}, Typesetting{2.0}, wide);
  describePhasePortrait(p, {0, 0, 800, 900}, Typesetting{2.0}, tall);
  const PixelRect a = wide.views[0].camera.viewport, b = tall.views[0].camera.viewport;
  EXPECT_GT(a.width / a.height, 2.2) << "follows the panel";
  EXPECT_LT(b.width / b.height, 1.5);
  EXPECT_GT(b.height, 0.7 * 900) << "no blank band under a fixed 2:1 plot";
  p.aspect = 2;
  describePhasePortrait(p, {0, 0, 800, 900}, Typesetting{2.0}, fixed);
  const PixelRect c = fixed.views[0].camera.viewport;
  EXPECT_NEAR(c.width / c.height, 2.0, 1e-9);
  // At scale 2 and twice the size: the same figure, every length doubled.
  p.aspect = 0;
  Frame one;
  describePhasePortrait(p, {0, 0, 800, 600}, Typesetting{2.0}, one);
  describePhasePortrait(p, {0, 0, 1600, 1200}, Typesetting{4.0}, twice);
  const PixelRect r1 = one.views[0].camera.viewport, r2 = twice.views[0].camera.viewport;
  EXPECT_NEAR(r2.x, 2 * r1.x, 1e-9);
  EXPECT_NEAR(r2.width, 2 * r1.width, 1e-9);
  EXPECT_NEAR(r2.height, 2 * r1.height, 1e-9);
  ASSERT_EQ(one.labels.size(), twice.labels.size());
  for (std::size_t i = 0; i < one.labels.size(); ++i) {
    EXPECT_DOUBLE_EQ(twice.labels[i].sizePx, 2 * one.labels[i].sizePx) << one.labels[i].text;
    EXPECT_NEAR(twice.labels[i].position.x(), 2 * one.labels[i].position.x(), 1e-9);
  }
}

TEST(PhasePortrait, ShadesAndExplainsWhereTheReducedEquationsHaveNoSolution) {
  PhasePortrait p;
  // No solution in a disc around (pi, pi/2).
  p.flow = [](double phi, double psi) {
    const double r = std::hypot(phi - kPi, 2 * (psi - kPi / 2));
    return r < 1 ? Eigen::Vector2d(NAN, NAN) : Eigen::Vector2d(1, 0);
  };
  Frame f;
  describePhasePortrait(p, {0, 0, 1000, 700}, Typesetting{2.0}, f);
  // One polygon whose outline lies on the disc's edge (not a staircase of
  // boxes): every point within a thousandth of it.
  const auto regions = shapesOf<Polygon>(f.views[0]);
  ASSERT_EQ(regions.size(), 1u);
  ASSERT_EQ(regions[0]->rings.size(), 1u);
  EXPECT_GT(regions[0]->rings[0].size(), 40u);
  for (const Vec2& q : regions[0]->rings[0])
    EXPECT_NEAR(std::hypot(q.x() - kPi, 2 * (q.y() - kPi / 2)), 1.0, 1e-3) << q.transpose();
  EXPECT_TRUE(shapesOf<Box>(f.views[0]).empty());
  bool explained = false;
  for (const Label& l : f.labels) explained |= l.text.find("undefined") != std::string::npos;
  EXPECT_TRUE(explained);
  // Everywhere defined: nothing shaded, nothing explained.
  p.flow = [](double, double) { return Eigen::Vector2d(1, 0); };
  Frame g;
  describePhasePortrait(p, {0, 0, 1000, 700}, Typesetting{2.0}, g);
  EXPECT_TRUE(shapesOf<Polygon>(g.views[0]).empty());
  for (const Label& l : g.labels) EXPECT_EQ(l.text.find("undefined"), std::string::npos);
}

TEST(PhasePortrait, APointAttractorIsADotAndTheLegendListsNamedCurves) {
  PhasePortrait p;
  p.curves.push_back({{{4.71, 1.57}, {4.71, 1.57}}, curveColor(0), "from v = (0.5, 0.1)", 2});
  p.curves.push_back({{{1.0, 1.0}, {2.0, 1.2}}, curveColor(1), "from v = (0.1, -1)", 2});
  Frame f;
  f.width = 800;
  f.height = 600;
  describePhasePortrait(p, {0, 0, 800, 600}, Typesetting{1.0}, f);
  const auto markers = shapesOf<Marker>(f.views[0]);
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_EQ(markers[0]->kind, Marker::Kind::kFilledCircle);
  int legend = 0;
  for (const Label& l : f.labels) legend += l.text.find("from v") != std::string::npos;
  EXPECT_EQ(legend, 2);
  EXPECT_NE(curveColor(0), curveColor(1));
}

}  // namespace
}  // namespace spp::frame
