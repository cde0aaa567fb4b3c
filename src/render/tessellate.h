#pragma once

#include <vector>

#include "frame/frame.h"

// Frame shapes into vertices, in pixels: plain CPU work with no GL, so that it
// can be tested on its own.
namespace spp::render {

struct StrokeVertex {
  float x, y;
  float across;     // signed distance from the centre line, pixels
  float halfWidth;  // of the stroke, pixels
  float r, g, b, a;
};

enum class ShapeKind { kEllipse = 0, kTriangle = 1, kBox = 2 };

struct ShapeVertex {
  float x, y;
  float localX, localY;  // in the shape's own frame, pixels
  float sizeX, sizeY, halfStroke, kind;
  float fill[4];
  float stroke[4];
};

// One pixel beyond a stroke's edge for the feather to fade out in.
inline constexpr double kFeatherMarginPx = 1.0;

// A polyline as a triangle list whose joins are mitred, so that consecutive
// segments neither overlap (a translucent trail would darken there) nor gap.
void appendPolyline(const frame::Polyline& line, const frame::Camera& camera,
                    std::vector<StrokeVertex>& out);
// A polyline already in pixels.
void appendPixelPolyline(const std::vector<frame::Vec2>& pixels,
                         const std::vector<frame::Color>& colors, double widthPx,
                         std::vector<StrokeVertex>& out);

// A filled polygon (world rings, even-odd) as trapezoids between the
// heights of its vertices, solid, with its outline as a one-pixel stroke of
// its colour over the edge so that the edge is antialiased as lines are.
void appendPolygon(const frame::Polygon& polygon, const frame::Camera& camera,
                   std::vector<StrokeVertex>& out);

// An ellipse (world units) as one quad.
void appendEllipse(const frame::Ellipse& e, const frame::Camera& camera,
                   std::vector<ShapeVertex>& out);
// A filled rectangle (world corners) as one quad.
void appendBox(const frame::Box& box, const frame::Camera& camera, std::vector<ShapeVertex>& out);
// A filled shape centred at `center` (pixels) whose frame's x axis is `axis`.
void appendShape(ShapeKind kind, const frame::Vec2& center, const frame::Vec2& axis,
                 const frame::Vec2& size, const frame::Color& fill, const frame::Color& stroke,
                 double strokePx, std::vector<ShapeVertex>& out);
// Markers and arrows as the shapes and strokes they are made of, in pixels:
// one geometry for the renderer and the SVG writer.
struct ShapePart {
  ShapeKind kind;
  frame::Vec2 center;  // a triangle's base centre; its apex is at center + axis * size.x
  frame::Vec2 axis;    // unit
  frame::Vec2 size;    // half-extents (a triangle: length, half-width)
  frame::Color fill;
  frame::Color stroke;
  double strokePx;  // centred on the edge
};
struct StrokePart {
  std::vector<frame::Vec2> points;
  frame::Color color;
  double widthPx;
};
struct MarkerParts {
  std::vector<StrokePart> strokes;  // drawn first
  std::vector<ShapePart> shapes;
};
MarkerParts markerParts(const frame::Marker& marker, const frame::Camera& camera);
MarkerParts arrowParts(const frame::Arrow& arrow, const frame::Camera& camera);

// A marker: squares and circles as shapes, a cross as two strokes.
void appendMarker(const frame::Marker& marker, const frame::Camera& camera,
                  std::vector<StrokeVertex>& strokes, std::vector<ShapeVertex>& shapes);
// An arrow: its shaft as a stroke, its head(s) as triangles.
void appendArrow(const frame::Arrow& arrow, const frame::Camera& camera,
                 std::vector<StrokeVertex>& strokes, std::vector<ShapeVertex>& shapes);

}  // namespace spp::render
