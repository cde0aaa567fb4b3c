#include "render/dashes.h"

#include <algorithm>
#include <numeric>

namespace spp::render {

using frame::Color;
using frame::Vec2;

namespace {

Color mix(const Color& a, const Color& b, float t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b), a.a + t * (b.a - a.a)};
}

}  // namespace

std::vector<PixelPath> cutDashes(const PixelPath& path, const std::vector<double>& dashPx) {
  const double period = std::accumulate(dashPx.begin(), dashPx.end(), 0.0);
  if (dashPx.empty() || !(period > 0)) return {path};
  const bool perPoint = path.colors.size() == path.points.size();
  const auto colorAt = [&](std::size_t i, double t) {
    if (!perPoint) return path.colors.empty() ? Color{} : path.colors[0];
    return mix(path.colors[i], path.colors[i + 1], static_cast<float>(t));
  };
  std::vector<PixelPath> pieces;
  PixelPath piece;
  const auto add = [&](const Vec2& p, const Color& c) {
    piece.points.push_back(p);
    if (perPoint || piece.colors.empty()) piece.colors.push_back(c);
  };
  std::size_t dash = 0;      // the pattern's entry we are in
  double left = dashPx[0];   // of it, pixels
  bool on = true;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const Vec2 a = path.points[i], b = path.points[i + 1];
    const double length = (b - a).norm();
    if (length <= 0) continue;
    double at = 0;  // along this segment
    if (on && piece.points.empty()) add(a, colorAt(i, 0));
    while (at < length) {
      const double step = std::min(left, length - at);
      at += step;
      left -= step;
      if (on) add(a + (b - a) * (at / length), colorAt(i, at / length));
      if (left > 0) continue;
      // The entry is used up: the next one, on or off.
      if (on && piece.points.size() > 1) pieces.push_back(std::move(piece));
      piece = {};
      dash = (dash + 1) % dashPx.size();
      left = dashPx[dash];
      on = !on;
      if (on) add(a + (b - a) * (at / length), colorAt(i, at / length));
    }
  }
  if (piece.points.size() > 1) pieces.push_back(std::move(piece));
  return pieces;
}

}  // namespace spp::render
