#include "render/vector_figure.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "render/cairo_document.h"
#include "render/cairo_font.h"
#include "render/stroke_groups.h"
#include "render/tessellate.h"

namespace spp::render {

using frame::Color;
using frame::Vec2;

namespace {

// The renderer caps a mitre at 4 half-widths (tessellate.cpp); cairo's limit
// is the same ratio (mitre length over width), beyond which it bevels.
constexpr double kMiterLimit = 4.0;

// A dash pattern as the renderer draws it: each dash reaches
// kFeatherMarginPx beyond both its ends (and the path starts that much
// earlier, stroke_groups.h), so each "on" grows and each "off" shrinks by two
// margins. An odd pattern is repeated once, as cairo would, so that its
// entries alternate on and off. Empty where the dashes would close up.
std::vector<double> renderedDashes(std::vector<double> dash) {
  if (dash.size() % 2 == 1) dash.insert(dash.end(), dash.begin(), dash.end());
  for (std::size_t i = 0; i < dash.size(); ++i) {
    dash[i] += (i % 2 == 0 ? 2 : -2) * kFeatherMarginPx;
    if (dash[i] < 0) return {};
  }
  return dash;
}

// GL's scissor box of a viewport: whole pixels, truncated as renderer.cpp
// passes them, rows counted from the bottom.
frame::PixelRect scissorOf(const frame::PixelRect& r, int height) {
  const double bottom = static_cast<int>(height - r.y - r.height);
  const double h = static_cast<int>(r.height);
  return {static_cast<double>(static_cast<int>(r.x)), height - bottom - h,
          static_cast<double>(static_cast<int>(r.width)), h};
}

frame::PixelRect intersection(const frame::PixelRect& a, const frame::PixelRect& b) {
  const double x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const double x1 = std::min(a.x + a.width, b.x + b.width);
  const double y1 = std::min(a.y + a.height, b.y + b.height);
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

// An overload set for std::visit.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// The points with those dropped that lie within `tolerancePx` of the chord
// between the points kept either side of them; the first and last kept.
std::vector<Vec2> withoutStraightRuns(const std::vector<Vec2>& points, double tolerancePx) {
  if (points.size() < 3) return points;
  std::vector<Vec2> kept = {points.front()};
  std::size_t from = 0;  // the last point kept
  for (std::size_t next = 2; next < points.size(); ++next) {
    const Vec2 chord = points[next] - points[from];
    const double length = chord.norm();
    bool straight = length > 0;
    for (std::size_t k = from + 1; straight && k < next; ++k) {
      const Vec2 d = points[k] - points[from];
      straight = std::abs(chord.x() * d.y() - chord.y() * d.x()) / length <= tolerancePx &&
                 d.dot(chord) >= 0 && d.dot(chord) <= length * length;
    }
    if (!straight) {
      from = next - 1;
      kept.push_back(points[from]);
    }
  }
  kept.push_back(points.back());
  return kept;
}

class Painter {
 public:
  Painter(cairo_t* cr, const frame::Frame& frame, bool opaqueOnly, GlyphAtlas& atlas,
          const CairoFont& font)
      : cr_(cr), frame_(frame), opaqueOnly_(opaqueOnly), atlas_(atlas), font_(font) {}

  void paint() {
    const Color& b = frame_.background;
    cairo_set_source_rgb(cr_, b.r, b.g, b.b);  // the renderer clears to opaque
    cairo_paint(cr_);
    for (const frame::View& v : frame_.views) view(v);
    for (const frame::Label& l : frame_.labels) label(l);
  }

 private:
  // PostScript has no transparency (cairo would rasterise what is
  // translucent): there a translucent colour is laid over the background.
  void source(const Color& c) {
    if (opaqueOnly_ && c.a < 1.0f) {
      const Color& b = frame_.background;
      const auto over = [&](float fg, float bg) { return bg + c.a * (fg - bg); };
      cairo_set_source_rgb(cr_, over(c.r, b.r), over(c.g, b.g), over(c.b, b.b));
      return;
    }
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  }

  void view(const frame::View& v) {
    const frame::PixelRect canvas{0, 0, static_cast<double>(frame_.width),
                                  static_cast<double>(frame_.height)};
    const frame::PixelRect clip = intersection(scissorOf(v.camera.viewport, frame_.height), canvas);
    if (clip.width <= 0 || clip.height <= 0) return;
    cairo_save(cr_);
    cairo_rectangle(cr_, clip.x, clip.y, clip.width, clip.height);
    cairo_clip(cr_);
    for (const frame::Shape& shape : v.shapes) {
      std::visit(
          Overloaded{
              [&](const frame::Polyline& line) { polyline(line, v.camera, clip); },
              [&](const frame::Ellipse& e) {
                fillAndStroke({.kind = ShapeKind::kEllipse,
                               .center = v.camera.toPixels(e.center),
                               .axis = Vec2(std::cos(e.angle), -std::sin(e.angle)),
                               .size = Vec2(e.semiMajor, e.semiMinor) * v.camera.pixelsPerUnit,
                               .fill = e.fill,
                               .stroke = e.stroke,
                               .strokePx = e.strokePx});
              },
              [&](const frame::Box& box) {
                const Vec2 a = v.camera.toPixels(box.min), c = v.camera.toPixels(box.max);
                fillAndStroke({.kind = ShapeKind::kBox,
                               .center = 0.5 * (a + c),
                               .axis = {1, 0},
                               .size = 0.5 * (c - a).cwiseAbs(),
                               .fill = box.fill,
                               .stroke = box.fill,
                               .strokePx = 0.0});
              },
              [&](const frame::Polygon& polygon) { fillPolygon(polygon, v.camera); },
              [&](const frame::Marker& m) { parts(markerParts(m, v.camera), clip); },
              [&](const frame::Arrow& a) { parts(arrowParts(a, v.camera), clip); },
          },
          shape);
    }
    cairo_restore(cr_);
  }

  // One path of every ring, filled even-odd: a region with its smooth edge.
  void fillPolygon(const frame::Polygon& polygon, const frame::Camera& camera) {
    cairo_new_path(cr_);
    for (const std::vector<Vec2>& ring : polygon.rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 p = camera.toPixels(ring[i]);
        if (i == 0) {
          cairo_move_to(cr_, p.x(), p.y());
        } else {
          cairo_line_to(cr_, p.x(), p.y());
        }
      }
      cairo_close_path(cr_);
    }
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
    source(polygon.fill);
    cairo_fill(cr_);
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
  }

  void polyline(const frame::Polyline& line, const frame::Camera& camera,
                const frame::PixelRect& clip) {
    PixelPath pixels;
    pixels.points.reserve(line.points.size());
    for (const Vec2& p : line.points) pixels.points.push_back(camera.toPixels(p));
    pixels.colors = line.colors;
    // A curve of one colour sampled every 0.01 time units has runs of points
    // that stand on a straight line to a hundredth of a pixel: in a file they
    // are bytes and no picture (Fig 10's SVG was 2.7 MB). A fade keeps every
    // point, its colours are per point.
    if (line.colors.size() <= 1) pixels.points = withoutStraightRuns(pixels.points, 0.01);
    stroke(pixels, line.widthPx, line.dashPx, clip);
  }

  void stroke(const PixelPath& path, double widthPx, const std::vector<double>& dashPx,
              const frame::PixelRect& clip) {
    if (widthPx <= 0) return;
    const std::vector<double> dashes = dashPx.empty() ? dashPx : renderedDashes(dashPx);
    cairo_set_line_width(cr_, widthPx);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_MITER);
    cairo_set_miter_limit(cr_, kMiterLimit);
    cairo_set_dash(cr_, dashes.data(), static_cast<int>(dashes.size()), 0.0);
    for (const StrokeGroup& group : strokeGroups(path, widthPx, clip, !dashes.empty())) {
      cairo_new_path(cr_);
      for (const std::vector<Vec2>& subpath : group.subpaths) {
        cairo_move_to(cr_, subpath[0].x(), subpath[0].y());
        for (std::size_t i = 1; i < subpath.size(); ++i)
          cairo_line_to(cr_, subpath[i].x(), subpath[i].y());
      }
      source(group.color);
      cairo_stroke(cr_);
    }
    cairo_set_dash(cr_, nullptr, 0, 0.0);
  }

  void parts(const MarkerParts& p, const frame::PixelRect& clip) {
    for (const StrokePart& s : p.strokes) stroke({s.points, {s.color}}, s.widthPx, {}, clip);
    for (const ShapePart& s : p.shapes) fillAndStroke(s);
  }

  // A shape as the renderer's distance field draws it: filled, and stroked
  // on its edge (a box's stroke rounds its corners outside).
  void fillAndStroke(const ShapePart& s) {
    if (s.size.x() <= 0 || s.size.y() <= 0) return;
    cairo_new_path(cr_);
    switch (s.kind) {
      case ShapeKind::kEllipse:
      case ShapeKind::kBox: {
        cairo_save(cr_);
        cairo_translate(cr_, s.center.x(), s.center.y());
        cairo_rotate(cr_, std::atan2(s.axis.y(), s.axis.x()));
        if (s.kind == ShapeKind::kBox) {
          cairo_rectangle(cr_, -s.size.x(), -s.size.y(), 2 * s.size.x(), 2 * s.size.y());
        } else {
          cairo_scale(cr_, s.size.x(), s.size.y());
          cairo_arc(cr_, 0, 0, 1, 0, 2 * std::numbers::pi);
          cairo_close_path(cr_);
        }
        cairo_restore(cr_);  // the path stays where it was drawn
        break;
      }
      case ShapeKind::kTriangle: {
        const Vec2 across(-s.axis.y(), s.axis.x());
        const Vec2 base0 = s.center + s.size.y() * across, apex = s.center + s.size.x() * s.axis;
        const Vec2 base1 = s.center - s.size.y() * across;
        cairo_move_to(cr_, base0.x(), base0.y());
        cairo_line_to(cr_, apex.x(), apex.y());
        cairo_line_to(cr_, base1.x(), base1.y());
        cairo_close_path(cr_);
        break;
      }
    }
    const bool stroked = s.strokePx > 0 && s.stroke.a > 0;
    if (s.fill.a > 0) {
      source(s.fill);
      cairo_fill_preserve(cr_);
    }
    if (stroked) {
      source(s.stroke);
      cairo_set_line_width(cr_, s.strokePx);
      cairo_set_line_join(
          cr_, s.kind == ShapeKind::kBox ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
      cairo_stroke_preserve(cr_);
    }
    cairo_new_path(cr_);
  }

  // The atlas's layout, glyph by glyph; one cairo call a run of one size, so
  // that a PDF keeps the text (and what each glyph stands for) as text.
  void label(const frame::Label& l) {
    const std::vector<SetGlyph> set = setGlyphs(atlas_, l);
    cairo_set_font_face(cr_, font_.face());
    source(l.color);
    for (std::size_t from = 0; from < set.size();) {
      std::size_t to = from;
      while (to < set.size() && set[to].sizePx == set[from].sizePx) ++to;
      std::string utf8;
      std::vector<cairo_glyph_t> glyphs;
      std::vector<cairo_text_cluster_t> clusters;
      for (std::size_t i = from; i < to; ++i) {
        const std::string character = encodeUtf8(std::u32string(1, set[i].codepoint));
        utf8 += character;
        glyphs.push_back({set[i].index, set[i].x, set[i].y});
        clusters.push_back({static_cast<int>(character.size()), 1});
      }
      cairo_set_font_size(cr_, set[from].sizePx);
      cairo_show_text_glyphs(cr_, utf8.data(), static_cast<int>(utf8.size()), glyphs.data(),
                             static_cast<int>(glyphs.size()), clusters.data(),
                             static_cast<int>(clusters.size()), cairo_text_cluster_flags_t{});
      from = to;
    }
  }

  cairo_t* cr_;
  const frame::Frame& frame_;
  bool opaqueOnly_;
  GlyphAtlas& atlas_;
  const CairoFont& font_;
};

}  // namespace

std::string vectorFigure(const frame::Frame& frame, const VectorPage& page, GlyphAtlas& atlas) {
  if (!(page.pixelsPerPoint > 0) || !std::isfinite(page.pixelsPerPoint)) {
    throw RenderError("a vector figure needs a positive number of pixels per point, got " +
                      std::to_string(page.pixelsPerPoint));
  }
  const CairoFont font(atlas.fontPath());
  CairoDocument document(page.format, frame.width / page.pixelsPerPoint,
                         frame.height / page.pixelsPerPoint);
  {
    const CairoContext cr(cairo_create(document.surface()));
    checkCairo(cairo_status(cr.get()), "to start drawing");
    // The frame's pixels as the page's user space.
    cairo_scale(cr.get(), 1.0 / page.pixelsPerPoint, 1.0 / page.pixelsPerPoint);
    const CairoFontOptions options(cairo_font_options_create());
    cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr.get(), options.get());
    Painter(cr.get(), frame, page.format == VectorFormat::kEps, atlas, font).paint();
    checkCairo(cairo_status(cr.get()), "drawing the figure");
  }
  return document.finish();
}

}  // namespace spp::render
