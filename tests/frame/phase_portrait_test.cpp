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
  Frame f;
  f.width = 1600;
  f.height = 1200;
  describePhasePortrait(p, {0, 0, 1600, 1200}, 1.0, f);
  ASSERT_EQ(f.views.size(), 2u) << "the plot, and its ticks";
  const Camera& c = f.views[0].camera;
  // One scale on both axes: the plot is twice as wide as high.
  EXPECT_NEAR(c.viewport.width, 2 * c.viewport.height, 1e-9);
  const Vec2 origin = c.toPixels({0, 0}), corner = c.toPixels({kTwoPi, kPi});
  EXPECT_NEAR(origin.x(), c.viewport.x, 1e-9);
  EXPECT_NEAR(origin.y(), c.viewport.y + c.viewport.height, 1e-9) << "psi up";
  EXPECT_NEAR(corner.x(), c.viewport.x + c.viewport.width, 1e-9);

  const auto markers = shapesOf<Marker>(f.views[0]);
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
  EXPECT_EQ(shapesOf<Polyline>(f.views[1]).size(), 5u + 3u) << "ticks at k pi / 2";
}

TEST(PhasePortrait, APointAttractorIsADotAndTheLegendListsNamedCurves) {
  PhasePortrait p;
  p.curves.push_back({{{4.71, 1.57}, {4.71, 1.57}}, curveColor(0), "from v = (0.5, 0.1)", 2});
  p.curves.push_back({{{1.0, 1.0}, {2.0, 1.2}}, curveColor(1), "from v = (0.1, -1)", 2});
  Frame f;
  f.width = 800;
  f.height = 600;
  describePhasePortrait(p, {0, 0, 800, 600}, 0.5, f);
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
