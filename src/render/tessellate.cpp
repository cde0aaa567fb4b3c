#include "render/tessellate.h"

#include <algorithm>
#include <cmath>

#include "render/dashes.h"

namespace spp::render {

using frame::Color;
using frame::Vec2;

namespace {

Vec2 perpendicular(const Vec2& d) { return {-d.y(), d.x()}; }

void push(std::vector<StrokeVertex>& out, const Vec2& p, double across, double halfWidth,
          const Color& c) {
  out.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(across),
                 static_cast<float>(halfWidth), c.r, c.g, c.b, c.a});
}

}  // namespace

void appendPixelPolyline(const std::vector<Vec2>& input, const std::vector<Color>& colors,
                         double widthPx, std::vector<StrokeVertex>& out) {
  // Drop repeated points: a zero-length segment has no direction.
  std::vector<Vec2> p;
  std::vector<Color> c;
  p.reserve(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (!p.empty() && (input[i] - p.back()).squaredNorm() < 1e-12) continue;
    p.push_back(input[i]);
    c.push_back(colors.size() == input.size() ? colors[i] : colors.empty() ? Color{} : colors[0]);
  }
  if (p.size() < 2) return;
  const double half = 0.5 * widthPx;
  const double reach = half + kFeatherMarginPx;
  // Per point: the offset of the strip's edge from the centre line.
  std::vector<Vec2> offset(p.size());
  std::vector<Vec2> direction(p.size() - 1);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) direction[i] = (p[i + 1] - p[i]).normalized();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 nPrev = perpendicular(direction[i == 0 ? 0 : i - 1]);
    const Vec2 nNext = perpendicular(direction[std::min(i, direction.size() - 1)]);
    Vec2 miter = nPrev + nNext;
    // A U-turn: no mitre exists; fall back to the incoming normal.
    miter = miter.squaredNorm() < 1e-12 ? nPrev : miter.normalized();
    // The mitre is longer than the half-width by 1 / cos(half the turn);
    // capped at 4x so a sharp corner does not shoot out a spike.
    const double scale = reach / std::max(0.25, miter.dot(nNext));
    offset[i] = miter * scale;
  }
  // Square caps within the feather margin at both ends.
  const Vec2 start = p.front() - direction.front() * kFeatherMarginPx;
  const Vec2 end = p.back() + direction.back() * kFeatherMarginPx;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 a = i == 0 ? start : p[i];
    const Vec2 b = i + 2 == p.size() ? end : p[i + 1];
    const Vec2 a0 = a + offset[i], a1 = a - offset[i];
    const Vec2 b0 = b + offset[i + 1], b1 = b - offset[i + 1];
    push(out, a0, reach, half, c[i]);
    push(out, a1, -reach, half, c[i]);
    push(out, b0, reach, half, c[i + 1]);
    push(out, b0, reach, half, c[i + 1]);
    push(out, a1, -reach, half, c[i]);
    push(out, b1, -reach, half, c[i + 1]);
  }
}

void appendPolyline(const frame::Polyline& line, const frame::Camera& camera,
                    std::vector<StrokeVertex>& out) {
  PixelPath pixels;
  pixels.points.reserve(line.points.size());
  for (const Vec2& p : line.points) pixels.points.push_back(camera.toPixels(p));
  if (line.dashPx.empty()) {
    appendPixelPolyline(pixels.points, line.colors, line.widthPx, out);
    return;
  }
  // Each dash a polyline of its own, with its own ends.
  pixels.colors = line.colors;
  for (const PixelPath& dash : cutDashes(pixels, line.dashPx))
    appendPixelPolyline(dash.points, dash.colors, line.widthPx, out);
}

void appendShape(ShapeKind kind, const Vec2& center, const Vec2& axis, const Vec2& size,
                 const Color& fill, const Color& stroke, double strokePx,
                 std::vector<ShapeVertex>& out) {
  const Vec2 ex = axis.normalized(), ey = perpendicular(ex);
  const double margin = 0.5 * strokePx + kFeatherMarginPx + 0.5;
  // The quad in the shape's frame: ellipses and boxes are centred, a triangle
  // runs from its base at 0 to its apex at size.x.
  const double x0 = kind == ShapeKind::kTriangle ? -margin : -size.x() - margin;
  const double x1 = size.x() + margin;
  const double y0 = -size.y() - margin, y1 = size.y() + margin;
  auto vertex = [&](double lx, double ly) {
    const Vec2 p = center + lx * ex + ly * ey;
    ShapeVertex v{static_cast<float>(p.x()),
                  static_cast<float>(p.y()),
                  static_cast<float>(lx),
                  static_cast<float>(ly),
                  static_cast<float>(size.x()),
                  static_cast<float>(size.y()),
                  static_cast<float>(0.5 * strokePx),
                  static_cast<float>(kind),
                  {fill.r, fill.g, fill.b, fill.a},
                  {stroke.r, stroke.g, stroke.b, stroke.a}};
    out.push_back(v);
  };
  vertex(x0, y0);
  vertex(x1, y0);
  vertex(x1, y1);
  vertex(x0, y0);
  vertex(x1, y1);
  vertex(x0, y1);
}

void appendPolygon(const frame::Polygon& polygon, const frame::Camera& camera,
                   std::vector<StrokeVertex>& out) {
  struct Segment {
    Vec2 a, b;  // a.y() < b.y()
  };
  std::vector<Segment> segments;
  std::vector<double> heights;
  std::vector<std::vector<Vec2>> rings;
  for (const std::vector<Vec2>& ring : polygon.rings) {
    std::vector<Vec2> pixels;
    for (const Vec2& p : ring) pixels.push_back(camera.toPixels(p));
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const Vec2 &p = pixels[i], &q = pixels[(i + 1) % pixels.size()];
      heights.push_back(p.y());
      if (p.y() != q.y()) segments.push_back(p.y() < q.y() ? Segment{p, q} : Segment{q, p});
    }
    rings.push_back(std::move(pixels));
  }
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  const Color& c = polygon.fill;
  // A vertex whose coverage is whole whatever its place: far inside a stroke.
  auto vertex = [&](const Vec2& p) {
    out.push_back(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f, 1e6f, c.r, c.g, c.b, c.a});
  };
  auto xAt = [](const Segment& s, double y) {
    return s.a.x() + (s.b.x() - s.a.x()) * (y - s.a.y()) / (s.b.y() - s.a.y());
  };
  // Each slab between two consecutive heights: the edges across it, sorted
  // by x at its middle, bound trapezoids in pairs (even-odd).
  for (std::size_t h = 0; h + 1 < heights.size(); ++h) {
    const double y0 = heights[h], y1 = heights[h + 1], mid = 0.5 * (y0 + y1);
    std::vector<const Segment*> across;
    for (const Segment& s : segments)
      if (s.a.y() <= y0 && s.b.y() >= y1) across.push_back(&s);
    std::sort(across.begin(), across.end(),
              [&](const Segment* l, const Segment* r) { return xAt(*l, mid) < xAt(*r, mid); });
    for (std::size_t j = 0; j + 1 < across.size(); j += 2) {
      const Vec2 a(xAt(*across[j], y0), y0), b(xAt(*across[j + 1], y0), y0);
      const Vec2 d(xAt(*across[j + 1], y1), y1), e(xAt(*across[j], y1), y1);
      vertex(a);
      vertex(b);
      vertex(d);
      vertex(a);
      vertex(d);
      vertex(e);
    }
  }
  for (std::vector<Vec2>& ring : rings) {
    if (ring.empty()) continue;
    ring.push_back(ring.front());
    appendPixelPolyline(ring, {c}, 1.0, out);
  }
}

void appendBox(const frame::Box& b, const frame::Camera& camera, std::vector<ShapeVertex>& out) {
  const Vec2 a = camera.toPixels(b.min), c = camera.toPixels(b.max);
  const Vec2 half = 0.5 * (c - a).cwiseAbs();
  appendShape(ShapeKind::kBox, 0.5 * (a + c), {1, 0}, half, b.fill, b.fill, 0.0, out);
}

void appendEllipse(const frame::Ellipse& e, const frame::Camera& camera,
                   std::vector<ShapeVertex>& out) {
  // World angles turn counter-clockwise with y up; pixels have y down.
  const Vec2 axis(std::cos(e.angle), -std::sin(e.angle));
  appendShape(ShapeKind::kEllipse, camera.toPixels(e.center), axis,
              Vec2(e.semiMajor, e.semiMinor) * camera.pixelsPerUnit, e.fill, e.stroke, e.strokePx,
              out);
}

MarkerParts markerParts(const frame::Marker& m, const frame::Camera& camera) {
  const Vec2 c = camera.toPixels(m.center);
  const double half = 0.5 * m.sizePx;
  const Color white{1, 1, 1, 1};
  MarkerParts parts;
  auto shape = [&](ShapeKind kind, const Vec2& center, const Vec2& axis, const Vec2& size,
                   const Color& fill, double strokePx) {
    parts.shapes.push_back({.kind = kind,
                            .center = center,
                            .axis = axis.normalized(),
                            .size = size,
                            .fill = fill,
                            .stroke = m.color,
                            .strokePx = strokePx});
  };
  using Kind = frame::Marker::Kind;
  switch (m.kind) {
    case Kind::kFilledSquare:
      shape(ShapeKind::kBox, c, {1, 0}, {half, half}, m.color, 0.0);
      break;
    case Kind::kFilledCircle:
      shape(ShapeKind::kEllipse, c, {1, 0}, {half, half}, m.color, 0.0);
      break;
    case Kind::kOpenCircle:
      // White inside, so that a trajectory under it does not show through.
      shape(ShapeKind::kEllipse, c, {1, 0}, {half, half}, white, m.strokePx);
      break;
    case Kind::kOpenSquare:
      shape(ShapeKind::kBox, c, {1, 0}, {half, half}, white, m.strokePx);
      break;
    case Kind::kDiamond:
      shape(ShapeKind::kBox, c, {1, 1}, {0.8 * half, 0.8 * half}, m.color, 0.0);
      break;
    case Kind::kTriangleUp:
    case Kind::kTriangleDown: {
      // Pixels have y down: "up" points to -y. The centroid sits at the centre.
      const Vec2 axis(0, m.kind == Kind::kTriangleUp ? -1 : 1);
      const double length = 1.7 * half;
      shape(ShapeKind::kTriangle, c - axis * (length / 3), axis, {length, half}, m.color, 0.0);
      break;
    }
    case Kind::kCross: {
      const double d = half / std::sqrt(2.0);
      parts.strokes.push_back(
          {.points = {c + Vec2(-d, -d), c + Vec2(d, d)}, .color = m.color, .widthPx = m.strokePx});
      parts.strokes.push_back(
          {.points = {c + Vec2(-d, d), c + Vec2(d, -d)}, .color = m.color, .widthPx = m.strokePx});
      break;
    }
  }
  return parts;
}

MarkerParts arrowParts(const frame::Arrow& arrow, const frame::Camera& camera) {
  MarkerParts parts;
  const Vec2 from = camera.toPixels(arrow.from), to = camera.toPixels(arrow.to);
  const double length = (to - from).norm();
  if (length < 1e-9) return parts;
  const Vec2 d = (to - from) / length;
  // A head never takes more than half the arrow.
  const double head = std::min(arrow.headLengthPx, 0.5 * length);
  const double headWidth = arrow.headWidthPx * head / arrow.headLengthPx;
  // An opaque shaft stops inside the head, so that no seam shows; a
  // translucent one at the head's base, or the overlap would blend twice.
  const double into = arrow.color.a < 1.0f ? 1.0 : 0.6;
  const Vec2 shaftStart = arrow.doubleHeaded ? from + d * (into * head) : from;
  const Vec2 shaftEnd = to - d * (into * head);
  parts.strokes.push_back(
      {.points = {shaftStart, shaftEnd}, .color = arrow.color, .widthPx = arrow.widthPx});
  const Color none{0, 0, 0, 0};
  const Vec2 size(head, 0.5 * headWidth);
  parts.shapes.push_back({.kind = ShapeKind::kTriangle,
                          .center = to - d * head,
                          .axis = d,
                          .size = size,
                          .fill = arrow.color,
                          .stroke = none,
                          .strokePx = 0.0});
  if (arrow.doubleHeaded) {
    parts.shapes.push_back({.kind = ShapeKind::kTriangle,
                            .center = from + d * head,
                            .axis = -d,
                            .size = size,
                            .fill = arrow.color,
                            .stroke = none,
                            .strokePx = 0.0});
  }
  return parts;
}

namespace {

void appendParts(const MarkerParts& parts, std::vector<StrokeVertex>& strokes,
                 std::vector<ShapeVertex>& shapes) {
  for (const StrokePart& s : parts.strokes)
    appendPixelPolyline(s.points, {s.color}, s.widthPx, strokes);
  for (const ShapePart& s : parts.shapes) {
    appendShape(s.kind, s.center, s.axis, s.size, s.fill, s.stroke, s.strokePx, shapes);
  }
}

}  // namespace

void appendMarker(const frame::Marker& m, const frame::Camera& camera,
                  std::vector<StrokeVertex>& strokes, std::vector<ShapeVertex>& shapes) {
  appendParts(markerParts(m, camera), strokes, shapes);
}

void appendArrow(const frame::Arrow& arrow, const frame::Camera& camera,
                 std::vector<StrokeVertex>& strokes, std::vector<ShapeVertex>& shapes) {
  appendParts(arrowParts(arrow, camera), strokes, shapes);
}

}  // namespace spp::render
