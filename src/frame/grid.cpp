#include "frame/grid.h"

#include <algorithm>
#include <cmath>

#include "frame/palette.h"

namespace spp::frame {

double niceStep(double span, double targetCount) {
  const double raw = span / targetCount;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / decade;
  const double nice = m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0;
  return nice * decade;
}

std::vector<Shape> worldGrid(const Camera& camera, double lineWidthPx) {
  // Named, not structured bindings: clang 14 (the fuzzer's) cannot capture those.
  const std::pair<Vec2, Vec2> world = camera.visibleWorld();
  const Vec2 lo = world.first, hi = world.second;
  const double step = niceStep(hi.y() - lo.y(), 7.0);
  std::vector<Shape> lines;
  auto line = [&](const Vec2& a, const Vec2& b, bool axis) {
    Polyline p;
    p.points = {a, b};
    p.colors = {axis ? palette::kGridAxis : palette::kGrid};
    p.widthPx = lineWidthPx;
    lines.emplace_back(std::move(p));
  };
  // Counted loops: far from the origin (beyond 2^53 steps) k + 1 == k.
  auto lines1d = [&](double from, double to, auto&& draw) {
    const double first = std::ceil(from / step);
    const auto count = static_cast<int>(std::min(1000.0, std::floor(to / step) - first + 1));
    for (int i = 0; i < count; ++i) draw((first + i) * step, first + i == 0);
  };
  lines1d(lo.x(), hi.x(), [&](double x, bool axis) { line({x, lo.y()}, {x, hi.y()}, axis); });
  lines1d(lo.y(), hi.y(), [&](double y, bool axis) { line({lo.x(), y}, {hi.x(), y}, axis); });
  return lines;
}

}  // namespace spp::frame
