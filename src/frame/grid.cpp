#include "frame/grid.h"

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
  const auto [lo, hi] = camera.visibleWorld();
  const double step = niceStep(hi.y() - lo.y(), 7.0);
  std::vector<Shape> lines;
  auto line = [&](const Vec2& a, const Vec2& b, bool axis) {
    Polyline p;
    p.points = {a, b};
    p.colors = {axis ? palette::kGridAxis : palette::kGrid};
    p.widthPx = lineWidthPx;
    lines.emplace_back(std::move(p));
  };
  for (double k = std::ceil(lo.x() / step); k * step <= hi.x(); ++k) {
    line({k * step, lo.y()}, {k * step, hi.y()}, k == 0);
  }
  for (double k = std::ceil(lo.y() / step); k * step <= hi.y(); ++k) {
    line({lo.x(), k * step}, {hi.x(), k * step}, k == 0);
  }
  return lines;
}

}  // namespace spp::frame
