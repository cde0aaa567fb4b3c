#include "frame/region_outline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spp::frame {
namespace {

double area(const std::vector<Vec2>& ring) {
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(twice);
}

// A disk on a coarse grid: one ring on the circle itself (bisection puts each
// crossing on it to 2^-16 of a cell), not the grid's staircase.
TEST(RegionOutline, ADiskIsOneRingOnItsCircle) {
  const Vec2 c(0.3, -0.2);
  const double r = 0.61;
  const auto rings = regionOutline([&](double x, double y) { return (Vec2(x, y) - c).norm() < r; },
                                   {-1, -1}, {1, 1}, 20, 20);
  ASSERT_EQ(rings.size(), 1u);
  for (const Vec2& p : rings[0])
    EXPECT_NEAR((p - c).norm(), r, 2.0 / 20 / 65536 * 2) << p.transpose();
  // The polygon through the crossings, a little inside the circle.
  EXPECT_NEAR(area(rings[0]), M_PI * r * r, 0.01 * M_PI * r * r);
  EXPECT_GT(rings[0].size(), 40u);
}

// An annulus: the outer ring and the hole's, filled even-odd.
TEST(RegionOutline, AnAnnulusHasItsHoleAsASecondRing) {
  const auto rings = regionOutline(
      [](double x, double y) {
        const double d = std::hypot(x, y);
        return d > 0.3 && d < 0.8;
      },
      {-1, -1}, {1, 1}, 40, 40);
  ASSERT_EQ(rings.size(), 2u);
  const double a0 = area(rings[0]), a1 = area(rings[1]);
  EXPECT_NEAR(std::max(a0, a1), M_PI * 0.64, 0.02);
  EXPECT_NEAR(std::min(a0, a1), M_PI * 0.09, 0.01);
}

// A region over the box's edge closes beyond it (where a view clips it):
// the half plane x > 0.5 is one ring around [0.5, 1] x [-1, 1].
TEST(RegionOutline, ARegionOverTheEdgeClosesBeyondIt) {
  const auto rings =
      regionOutline([](double x, double) { return x > 0.5; }, {-1, -1}, {1, 1}, 16, 16);
  ASSERT_EQ(rings.size(), 1u);
  double minX = 10, maxX = -10;
  for (const Vec2& p : rings[0]) {
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
  }
  EXPECT_NEAR(minX, 0.5, 1e-4);
  EXPECT_GT(maxX, 1.0);
  // Its corners beyond the box cut across a cell: within 2 % of the rectangle.
  EXPECT_NEAR(area(rings[0]), (maxX - 0.5) * (2 + 2.0 / 16), 0.02 * (maxX - 0.5) * 2);
}

TEST(RegionOutline, NothingInsideGivesNoRing) {
  EXPECT_TRUE(regionOutline([](double, double) { return false; }, {0, 0}, {1, 1}, 8, 8).empty());
}

}  // namespace
}  // namespace spp::frame
