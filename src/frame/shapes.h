#pragma once

#include <utility>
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
// apart, along the whole path (the dots run on across its bends). One
// polyline with a dash pattern: the renderer cuts the dots, a vector figure
// strokes one dashed path.
inline Polyline dottedLine(std::vector<Vec2> points, const Color& color, double widthPx,
                           double periodPx) {
  Polyline p = solidLine(std::move(points), color, widthPx);
  if (periodPx > widthPx) p.dashPx = {widthPx, periodPx - widthPx};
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

// A view over a plot whose world is the plot in pixels, origin at its lower
// left: for data mapped onto the plot's width and height.
inline View plotView(const PixelRect& plot) {
  View view;
  view.camera.viewport = plot;
  view.camera.pixelsPerUnit = 1;
  view.camera.center = {0.5 * plot.width, 0.5 * plot.height};
  return view;
}

}  // namespace spp::frame
