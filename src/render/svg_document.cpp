#include "render/svg_document.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <variant>

#include "render/tessellate.h"
#include "util/markup_escape.h"

namespace spp::render {

using frame::Color;
using frame::Vec2;

namespace {

// Coordinates to a hundredth of a pixel: finer than any renderer resolves,
// and the same document on every run.
std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", std::abs(x) < 0.005 ? 0.0 : x);
  std::string s = buffer;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string hex(const Color& c) {
  auto byte = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buffer;
}

// fill="..." or stroke="..." with its opacity where not opaque.
std::string paint(const char* what, const Color& c) {
  if (c.a <= 0.0f) return std::string(" ") + what + "=\"none\"";
  std::string s = std::string(" ") + what + "=\"" + hex(c) + "\"";
  if (c.a < 1.0f) s += std::string(" ") + what + "-opacity=\"" + num(c.a) + "\"";
  return s;
}

std::string pathData(const std::vector<Vec2>& points) {
  std::string d;
  for (std::size_t i = 0; i < points.size(); ++i) {
    d += (i == 0 ? "M" : " L") + num(points[i].x()) + " " + num(points[i].y());
  }
  return d;
}

// Butt caps and mitred joins, as the renderer's strokes.
void strokePath(std::string& out, const std::vector<Vec2>& points, const Color& color,
                double widthPx) {
  if (points.size() < 2 || color.a <= 0.0f) return;
  out += "<path d=\"" + pathData(points) + "\" fill=\"none\"" + paint("stroke", color) +
         " stroke-width=\"" + num(widthPx) + "\" stroke-linejoin=\"miter\"/>\n";
}

// Points closer than this (pixels) to the last one kept add nothing a viewer
// can see and are left out: a trajectory sampled every 0.01 has thousands.
constexpr double kPathResolutionPx = 0.25;

void polyline(std::string& out, const frame::Polyline& line, const frame::Camera& camera) {
  const bool perPoint = line.colors.size() == line.points.size() && line.colors.size() >= 2;
  std::vector<Vec2> pixels;
  std::vector<Color> colors;
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const Vec2 p = camera.toPixels(line.points[i]);
    const bool last = i + 1 == line.points.size();
    if (!pixels.empty() && !last && (p - pixels.back()).norm() < kPathResolutionPx) continue;
    pixels.push_back(p);
    if (perPoint) colors.push_back(line.colors[i]);
  }
  if (!perPoint) {
    strokePath(out, pixels, line.colors.empty() ? Color{} : line.colors[0], line.widthPx);
    return;
  }
  // A colour per point (a fading trail): one segment each, in the mean colour of its ends.
  for (std::size_t i = 0; i + 1 < pixels.size(); ++i) {
    const Color& a = colors[i];
    const Color& b = colors[i + 1];
    const Color mean{0.5f * (a.r + b.r), 0.5f * (a.g + b.g), 0.5f * (a.b + b.b),
                     0.5f * (a.a + b.a)};
    strokePath(out, {pixels[i], pixels[i + 1]}, mean, line.widthPx);
  }
}

void shape(std::string& out, const ShapePart& s) {
  const std::string style =
      paint("fill", s.fill) +
      (s.strokePx > 0 ? paint("stroke", s.stroke) + " stroke-width=\"" + num(s.strokePx) + "\""
                      : std::string());
  const double degrees = std::atan2(s.axis.y(), s.axis.x()) * 180.0 / std::numbers::pi;
  const std::string rotate = std::abs(degrees) < 1e-9
                                 ? std::string()
                                 : " transform=\"rotate(" + num(degrees) + " " + num(s.center.x()) +
                                       " " + num(s.center.y()) + ")\"";
  switch (s.kind) {
    case ShapeKind::kEllipse:
      out += "<ellipse cx=\"" + num(s.center.x()) + "\" cy=\"" + num(s.center.y()) + "\" rx=\"" +
             num(s.size.x()) + "\" ry=\"" + num(s.size.y()) + "\"" + rotate + style + "/>\n";
      break;
    case ShapeKind::kBox:
      out += "<rect x=\"" + num(s.center.x() - s.size.x()) + "\" y=\"" +
             num(s.center.y() - s.size.y()) + "\" width=\"" + num(2 * s.size.x()) + "\" height=\"" +
             num(2 * s.size.y()) + "\"" + rotate + style + "/>\n";
      break;
    case ShapeKind::kTriangle: {
      const Vec2 across(-s.axis.y(), s.axis.x());
      const std::vector<Vec2> corners = {s.center + s.size.y() * across,
                                         s.center + s.size.x() * s.axis,
                                         s.center - s.size.y() * across};
      out += "<path d=\"" + pathData(corners) + " Z\"" + style + "/>\n";
      break;
    }
  }
}

void parts(std::string& out, const MarkerParts& p) {
  for (const StrokePart& s : p.strokes) strokePath(out, s.points, s.color, s.widthPx);
  for (const ShapePart& s : p.shapes) shape(out, s);
}

void view(std::string& out, const frame::View& v, int index) {
  const frame::PixelRect& r = v.camera.viewport;
  const std::string id = "view" + std::to_string(index);
  out += "<clipPath id=\"" + id + "\"><rect x=\"" + num(r.x) + "\" y=\"" + num(r.y) +
         "\" width=\"" + num(r.width) + "\" height=\"" + num(r.height) + "\"/></clipPath>\n";
  out += "<g clip-path=\"url(#" + id + ")\">\n";
  for (const frame::Shape& s : v.shapes) {
    std::visit(
        [&](const auto& item) {
          using T = std::decay_t<decltype(item)>;
          if constexpr (std::is_same_v<T, frame::Polyline>) {
            polyline(out, item, v.camera);
          } else if constexpr (std::is_same_v<T, frame::Ellipse>) {
            const Vec2 axis(std::cos(item.angle), -std::sin(item.angle));
            shape(out, {.kind = ShapeKind::kEllipse,
                        .center = v.camera.toPixels(item.center),
                        .axis = axis,
                        .size = Vec2(item.semiMajor, item.semiMinor) * v.camera.pixelsPerUnit,
                        .fill = item.fill,
                        .stroke = item.stroke,
                        .strokePx = item.strokePx});
          } else if constexpr (std::is_same_v<T, frame::Box>) {
            const Vec2 a = v.camera.toPixels(item.min), c = v.camera.toPixels(item.max);
            shape(out, {.kind = ShapeKind::kBox,
                        .center = 0.5 * (a + c),
                        .axis = {1, 0},
                        .size = 0.5 * (c - a).cwiseAbs(),
                        .fill = item.fill,
                        .stroke = item.fill,
                        .strokePx = 0.0});
          } else if constexpr (std::is_same_v<T, frame::Marker>) {
            parts(out, markerParts(item, v.camera));
          } else {
            static_assert(std::is_same_v<T, frame::Arrow>, "a shape without an SVG form");
            parts(out, arrowParts(item, v.camera));
          }
        },
        s);
  }
  out += "</g>\n";
}

void label(std::string& out, const frame::Label& l, GlyphAtlas& atlas) {
  const std::vector<LabelRun> runs = labelRuns(atlas, l);
  if (runs.empty()) return;
  out += "<text" + paint("fill", l.color) + ">";
  for (const LabelRun& r : runs) {
    out += "<tspan x=\"" + num(r.x) + "\" y=\"" + num(r.y) + "\" font-size=\"" + num(r.sizePx) +
           "\">" + util::markupEscaped(r.text) + "</tspan>";
  }
  out += "</text>\n";
}

}  // namespace

std::string svgDocument(const frame::Frame& frame, GlyphAtlas& atlas) {
  const std::string w = std::to_string(frame.width), h = std::to_string(frame.height);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" +
         h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  out +=
      "<rect width=\"" + w + "\" height=\"" + h + "\"" + paint("fill", frame.background) + "/>\n";
  for (std::size_t i = 0; i < frame.views.size(); ++i)
    view(out, frame.views[i], static_cast<int>(i));
  // xml:space keeps the spaces of a run that begins or ends with one.
  out += "<g font-family=\"" + util::markupEscaped(atlas.familyName()) +
         "\" xml:space=\"preserve\">\n";
  for (const frame::Label& l : frame.labels) label(out, l, atlas);
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace spp::render
