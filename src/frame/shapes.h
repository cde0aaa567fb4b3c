#pragma once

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
