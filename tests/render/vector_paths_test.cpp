// A path's dashes, as the renderer cuts them, and a path's colour groups, as
// a vector figure strokes them: plain geometry.
#include <gtest/gtest.h>

#include "render/dashes.h"
#include "render/stroke_groups.h"
#include "render/tessellate.h"

namespace spp::render {
namespace {

using frame::Color;
using frame::Vec2;

TEST(CutDashes, RunOnAcrossBendsAndKeepADashOverABendWhole) {
  // An L of 10 + 10 pixels, dashes 3 on 2 off: on at 0-3, 5-8, 10-13, 15-18.
  const PixelPath l{{{0, 0}, {10, 0}, {10, 10}}, {Color::rgb(0x000000)}};
  const std::vector<PixelPath> dashes = cutDashes(l, {3, 2});
  ASSERT_EQ(dashes.size(), 4u);
  EXPECT_TRUE(dashes[0].points.front().isApprox(Vec2(0, 0)));
  EXPECT_TRUE(dashes[0].points.back().isApprox(Vec2(3, 0)));
  EXPECT_TRUE(dashes[1].points.front().isApprox(Vec2(5, 0)));
  EXPECT_TRUE(dashes[1].points.back().isApprox(Vec2(8, 0)));
  // 10-13 along the path: the corner is inside it.
  ASSERT_EQ(dashes[2].points.size(), 2u);
  EXPECT_TRUE(dashes[2].points.front().isApprox(Vec2(10, 0)));
  EXPECT_TRUE(dashes[2].points.back().isApprox(Vec2(10, 3)));
  EXPECT_TRUE(dashes[3].points.back().isApprox(Vec2(10, 8)));
  EXPECT_EQ(dashes[0].colors.size(), 1u) << "one colour for all stays one";

  const std::vector<PixelPath> bent = cutDashes(l, {12, 100});
  ASSERT_EQ(bent.size(), 1u);
  ASSERT_EQ(bent[0].points.size(), 3u) << "over the bend, one piece";
  EXPECT_TRUE(bent[0].points[2].isApprox(Vec2(10, 2)));
}

TEST(CutDashes, InterpolateColoursAndLeaveASolidPatternWhole) {
  const PixelPath fade{{{0, 0}, {10, 0}}, {Color{0, 0, 0, 0}, Color{0, 0, 0, 1}}};
  const std::vector<PixelPath> dashes = cutDashes(fade, {2, 3});
  ASSERT_EQ(dashes.size(), 2u);
  ASSERT_EQ(dashes[1].colors.size(), 2u);
  EXPECT_FLOAT_EQ(dashes[1].colors[0].a, 0.5f);
  EXPECT_FLOAT_EQ(dashes[1].colors[1].a, 0.7f);
  EXPECT_EQ(cutDashes(fade, {}).size(), 1u);
  EXPECT_EQ(cutDashes(fade, {0, 0}).size(), 1u);
}

TEST(CutDashes, TheRendererDrawsADashedLineAsItsDashes) {
  frame::Polyline line;
  line.points = {{0, 0}, {100, 0}};
  line.colors = {Color::rgb(0x000000)};
  line.widthPx = 2;
  frame::Camera camera;
  camera.viewport = {0, 0, 200, 200};
  std::vector<StrokeVertex> solid, dashed;
  appendPolyline(line, camera, solid);
  line.dashPx = {2, 8};
  appendPolyline(line, camera, dashed);
  EXPECT_EQ(solid.size(), 6u);
  EXPECT_EQ(dashed.size(), 10 * 6u) << "ten dots, a quad each";
}

const frame::PixelRect kCanvas{0, 0, 100, 100};

TEST(StrokeGroups, OneColourIsOnePathThatReachesAMarginBeyondItsEnds) {
  const PixelPath zigzag{{{10, 10}, {20, 30}, {30, 10}, {40, 30}}, {Color::rgb(0x123456)}};
  const std::vector<StrokeGroup> groups = strokeGroups(zigzag, 2, kCanvas, false);
  ASSERT_EQ(groups.size(), 1u);
  ASSERT_EQ(groups[0].subpaths.size(), 1u);
  ASSERT_EQ(groups[0].subpaths[0].size(), 4u);
  EXPECT_NEAR((groups[0].subpaths[0][0] - Vec2(10, 10)).norm(), kFeatherMarginPx, 1e-9);
  EXPECT_EQ(groups[0].color, Color::rgb(0x123456)) << "a single colour is kept exactly";
}

TEST(StrokeGroups, AFadeIsAFewStepsAndWhatIsOffTheCanvasIsDropped) {
  PixelPath fade;
  for (int i = 0; i <= 1000; ++i) {
    fade.points.push_back({-100 + 0.3 * i, 50});
    fade.colors.push_back(Color{0, 0, 1, static_cast<float>(i) / 1000});
  }
  const std::vector<StrokeGroup> groups = strokeGroups(fade, 2, kCanvas, false);
  EXPECT_LE(groups.size(), static_cast<std::size_t>(kColorSteps));
  std::size_t points = 0;
  for (const StrokeGroup& g : groups) {
    ASSERT_EQ(g.subpaths.size(), 1u) << "a step of a monotonic fade is one stretch";
    for (const Vec2& p : g.subpaths[0]) EXPECT_GT(p.x(), -3.5) << "nothing far off the left";
    points += g.subpaths[0].size();
  }
  EXPECT_LT(points, 400u) << "the 330 points on or near the canvas, and the groups' ends";
  // Kept whole where asked (a dashed line).
  std::size_t all = 0;
  for (const StrokeGroup& g : strokeGroups(fade, 2, kCanvas, true))
    for (const auto& s : g.subpaths) all += s.size();
  EXPECT_GT(all, 950u) << "all but the invisible start";
}

TEST(StrokeGroups, PointsCloserThanAQuarterPixelAreLeftOut) {
  PixelPath dense;
  for (int i = 0; i <= 100; ++i) dense.points.push_back({10 + 0.01 * i, 10});
  dense.colors = {Color::rgb(0x000000)};
  const std::vector<StrokeGroup> groups = strokeGroups(dense, 1, kCanvas, false);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_LE(groups[0].subpaths[0].size(), 6u);
}

}  // namespace
}  // namespace spp::render
