#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

// A frame as plain data: what to draw, in which colours, where, with which
// camera. Made by the frame description layer, drawn by the render layer;
// nothing here knows of GL.
namespace spp::frame {

using Vec2 = Eigen::Vector2d;

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  static constexpr Color rgb(unsigned hex, float alpha = 1.0f) {
    return {static_cast<float>((hex >> 16) & 0xff) / 255.0f,
            static_cast<float>((hex >> 8) & 0xff) / 255.0f, static_cast<float>(hex & 0xff) / 255.0f,
            alpha};
  }
  Color withAlpha(float alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color&) const = default;
};

// A rectangle of the image in pixels, origin at the top-left, y down.
struct PixelRect {
  double x = 0, y = 0, width = 0, height = 0;
};

// Maps world coordinates (y up) into a viewport: the world point `center` lands
// at the viewport's centre, one world unit is `pixelsPerUnit` pixels along x
// and `yScale` times that along y: 1 (the particle view) keeps circles round
// at any image size; a plot may stretch one axis to fill its space.
struct Camera {
  Vec2 center{0, 0};
  double pixelsPerUnit = 1.0;
  PixelRect viewport;
  double yScale = 1.0;

  Vec2 toPixels(const Vec2& world) const {
    return {viewport.x + 0.5 * viewport.width + (world.x() - center.x()) * pixelsPerUnit,
            viewport.y + 0.5 * viewport.height - (world.y() - center.y()) * pixelsPerUnit * yScale};
  }
  Vec2 toWorld(const Vec2& pixel) const {
    return {
        center.x() + (pixel.x() - viewport.x - 0.5 * viewport.width) / pixelsPerUnit,
        center.y() - (pixel.y() - viewport.y - 0.5 * viewport.height) / (pixelsPerUnit * yScale)};
  }
  // The world rectangle the viewport shows: (min corner, max corner).
  std::pair<Vec2, Vec2> visibleWorld() const {
    const Vec2 half(0.5 * viewport.width / pixelsPerUnit,
                    0.5 * viewport.height / (pixelsPerUnit * yScale));
    return {center - half, center + half};
  }
  // The same map of the world over another viewport: for what may cross a
  // plot's edge (a marker on it) and must not be cut by it.
  Camera over(const PixelRect& bigger) const {
    Camera c = *this;
    c.viewport = bigger;
    c.center = toWorld({bigger.x + 0.5 * bigger.width, bigger.y + 0.5 * bigger.height});
    return c;
  }
};

// Shapes. Sizes in world units are marked so; widths of strokes are in pixels,
// so that lines keep their weight whatever the zoom.
struct Ellipse {
  Vec2 center;
  double semiMajor = 0;  // along `angle`
  double semiMinor = 0;
  double angle = 0;  // of the major axis, radians from +x
  Color fill;
  Color stroke;
  double strokePx = 0;
};

// A thick polyline with a colour per point (the trail fades along it).
struct Polyline {
  std::vector<Vec2> points;
  std::vector<Color> colors;  // one per point, or one for all
  double widthPx = 1;
  // Dashes along the whole path, in pixels: on, off, on, off, ... from its
  // start, running on across its bends; empty: solid. One shape however many
  // dashes, so that a vector figure strokes it as one dashed path.
  std::vector<double> dashPx;
};

struct Arrow {
  Vec2 from;
  Vec2 to;
  Color color;
  double widthPx = 2;
  double headLengthPx = 12;
  double headWidthPx = 10;
  bool doubleHeaded = false;  // an axis, not a direction (the field E E)
};

// A symbol of a fixed size in pixels at a world point: the paper's marks for
// fixed points (filled square: stable; open circle: unstable; cross: saddle).
struct Marker {
  enum class Kind {
    kFilledSquare,
    kOpenCircle,
    kCross,
    kFilledCircle,
    kOpenSquare,
    kDiamond,
    kTriangleUp,
    kTriangleDown,
  };
  Vec2 center;
  Kind kind = Kind::kFilledCircle;
  double sizePx = 10;  // the symbol's full width
  Color color;
  double strokePx = 2;
};

// A filled rectangle between two world corners (a shaded region, a panel
// behind labels).
struct Box {
  Vec2 min;
  Vec2 max;
  Color fill;
};

// A filled region of the world bounded by closed rings, filled even-odd (a
// ring inside another is a hole): a shaded region with a smooth outline,
// not a staircase of boxes.
struct Polygon {
  std::vector<std::vector<Vec2>> rings;
  Color fill;
};

using Shape = std::variant<Ellipse, Polyline, Arrow, Marker, Box, Polygon>;

// A part of the image with its own camera; shapes are clipped to its viewport.
struct View {
  Camera camera;
  std::vector<Shape> shapes;  // drawn in order
};

enum class Anchor { kLeft, kCenter, kRight };

// Text in pixels: `position` is the start (or centre, or end) of the baseline.
struct Label {
  std::string
      text;  // UTF-8, Greek letters as themselves; sub- and superscripts as math_text.h says
  Vec2 position;
  double sizePx = 16;
  Color color;
  Anchor anchor = Anchor::kLeft;
  // Wider than this (pixels), the text is cut short with an ellipsis; 0: no limit.
  double maxWidthPx = 0;
};

struct Frame {
  int width = 0;
  int height = 0;
  Color background{1, 1, 1, 1};
  // A figure of a physical size: its pixels per point (dpi / 72), so that a
  // vector page comes out at that size; 0: a pixel a point.
  double pagePixelsPerPoint = 0;
  std::vector<View> views;    // drawn in order
  std::vector<Label> labels;  // drawn last, over everything
};

}  // namespace spp::frame
