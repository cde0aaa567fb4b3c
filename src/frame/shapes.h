#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "frame/frame.h"

namespace spp::frame {

// A polyline of one colour.
inline Polyline solidLine(std::vector<Vec2> points, const Color& color, double widthPx) {
  Polyline p;
  p.points = std::move(points);
  p.colors = {color};
  p.widthPx = widthPx;
  return p;
}

// A dotted line through points in pixels: dots `widthPx` long, `periodPx`
// apart, along the whole path (the dots run on across its bends).
inline std::vector<Polyline> dottedLine(const std::vector<Vec2>& points, const Color& color,
                                        double widthPx, double periodPx) {
  std::vector<Polyline> dots;
  double phase = 0;  // distance along the path from the start of the current period
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i], b = points[i + 1];
    const double length = (b - a).norm();
    if (length <= 0) continue;
    const Vec2 d = (b - a) / length;
    for (double at = -phase; at < length; at += periodPx) {
      const double from = std::max(at, 0.0), to = std::min(at + widthPx, length);
      if (to > from) dots.push_back(solidLine({a + from * d, a + to * d}, color, widthPx));
    }
    phase = std::fmod(phase + length, periodPx);
  }
  return dots;
}

// A view over `rect` whose world unit is a pixel, y up: pixel (x, y) is world
// (x, -y), see toWorld. For ticks and legends drawn around a plot.
inline View pixelView(const PixelRect& rect) {
  View view;
  view.camera.viewport = rect;
  view.camera.pixelsPerUnit = 1;
  view.camera.center = {rect.x + 0.5 * rect.width, -(rect.y + 0.5 * rect.height)};
  return view;
}
inline Vec2 toWorld(const Vec2& pixel) { return {pixel.x(), -pixel.y()}; }

}  // namespace spp::frame
