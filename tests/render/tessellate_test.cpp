#include "render/tessellate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spp::render {
namespace {

using frame::Vec2;

TEST(Tessellate, AStraightStrokeIsOneQuadWithSignedAcrossDistances) {
  std::vector<StrokeVertex> v;
  appendPixelPolyline({{10, 10}, {110, 10}}, {frame::Color{1, 0, 0, 1}}, 4.0, v);
  ASSERT_EQ(v.size(), 6u);
  for (const StrokeVertex& x : v) {
    EXPECT_FLOAT_EQ(x.halfWidth, 2.0f);
    // The quad reaches one pixel beyond the edge, for the feather.
    EXPECT_FLOAT_EQ(std::abs(x.across), 3.0f);
    EXPECT_FLOAT_EQ(std::abs(x.y - 10.0f), 3.0f) << "across is the distance from the line";
    EXPECT_TRUE(x.x == 9.0f || x.x == 111.0f) << "square caps within the feather";
  }
}

TEST(Tessellate, JoinsAreMitredSoSegmentsShareTheirEdges) {
  std::vector<StrokeVertex> v;
  appendPixelPolyline({{0, 0}, {100, 0}, {100, 100}}, {frame::Color{}}, 2.0, v);
  ASSERT_EQ(v.size(), 12u);
  // The corner vertices of the first quad's far end equal the second quad's near end.
  EXPECT_FLOAT_EQ(v[2].x, v[6].x);
  EXPECT_FLOAT_EQ(v[2].y, v[6].y);
  EXPECT_FLOAT_EQ(v[5].x, v[7].x);
  EXPECT_FLOAT_EQ(v[5].y, v[7].y);
  // A right-angle mitre sits sqrt(2) times the reach from the corner.
  EXPECT_NEAR(std::hypot(v[2].x - 100.0, v[2].y), 2.0 * std::sqrt(2.0), 1e-5);
}

TEST(Tessellate, SkipsRepeatedPointsAndDegenerateLines) {
  std::vector<StrokeVertex> v;
  appendPixelPolyline({{5, 5}, {5, 5}}, {frame::Color{}}, 2.0, v);
  EXPECT_TRUE(v.empty());
  appendPixelPolyline({{0, 0}, {0, 0}, {10, 0}}, {frame::Color{}}, 2.0, v);
  EXPECT_EQ(v.size(), 6u);
}

TEST(Tessellate, EllipseQuadCoversTheRotatedBodyInPixels) {
  frame::Camera camera;
  camera.center = {0, 0};
  camera.pixelsPerUnit = 100.0;
  camera.viewport = {0, 0, 400, 400};
  frame::Ellipse e{{0.5, 0.0}, 0.4, 0.2, M_PI / 2, {}, {}, 2.0};
  std::vector<ShapeVertex> v;
  appendEllipse(e, camera, v);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_FLOAT_EQ(v[0].sizeX, 40.0f);
  EXPECT_FLOAT_EQ(v[0].sizeY, 20.0f);
  for (const ShapeVertex& x : v) {
    // The major axis along world +y is along pixel -y: |dy| carries the 40 px.
    EXPECT_NEAR(std::abs(x.y - 200.0f), 40.0f + 1.0f + 1.0f + 0.5f, 1e-4);
    EXPECT_NEAR(std::abs(x.x - 250.0f), 20.0f + 2.5f, 1e-4);
  }
}

TEST(Tessellate, ArrowHeadEndsAtTheTip) {
  frame::Camera camera;
  camera.pixelsPerUnit = 10.0;
  camera.viewport = {0, 0, 200, 200};
  frame::Arrow a{{0, 0}, {5, 0}, {}, 2.0, 12.0, 10.0, false};
  std::vector<StrokeVertex> strokes;
  std::vector<ShapeVertex> shapes;
  appendArrow(a, camera, strokes, shapes);
  ASSERT_EQ(shapes.size(), 6u);
  EXPECT_FLOAT_EQ(shapes[0].kind, static_cast<float>(ShapeKind::kTriangle));
  EXPECT_FLOAT_EQ(shapes[0].sizeX, 12.0f) << "head length";
  // The head's quad reaches the tip at (150, 100) plus the feather margin.
  float maxX = 0;
  for (const ShapeVertex& s : shapes) maxX = std::max(maxX, s.x);
  EXPECT_NEAR(maxX, 150.0f + 1.5f, 1e-4f);
  ASSERT_EQ(strokes.size(), 6u);
}

}  // namespace
}  // namespace spp::render
