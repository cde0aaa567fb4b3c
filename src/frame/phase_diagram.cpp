#include "frame/phase_diagram.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"

namespace spp::frame {
namespace {

using analysis::Motion;

Marker::Kind markerOf(DiagramSymbol s) {
  switch (s) {
    case DiagramSymbol::kCross:
      return Marker::Kind::kCross;
    case DiagramSymbol::kDiamond:
      return Marker::Kind::kDiamond;
    case DiagramSymbol::kSquare:
      return Marker::Kind::kOpenSquare;
    case DiagramSymbol::kCircle:
      return Marker::Kind::kOpenCircle;
    case DiagramSymbol::kTriangleUp:
      return Marker::Kind::kTriangleUp;
    case DiagramSymbol::kTriangleDown:
      return Marker::Kind::kTriangleDown;
    case DiagramSymbol::kUnclassified:
      return Marker::Kind::kFilledCircle;
  }
  return Marker::Kind::kFilledCircle;
}

// One colour a motion, besides the shape (Okabe-Ito).
Color colorOf(DiagramSymbol s) {
  switch (s) {
    case DiagramSymbol::kCross:
      return Color::rgb(0x0072b2);
    case DiagramSymbol::kDiamond:
      return Color::rgb(0xd55e00);
    case DiagramSymbol::kSquare:
      return Color::rgb(0x009e73);
    case DiagramSymbol::kCircle:
      return Color::rgb(0x222222);
    case DiagramSymbol::kTriangleUp:
      return Color::rgb(0xcc79a7);
    case DiagramSymbol::kTriangleDown:
      return Color::rgb(0xe69f00);
    case DiagramSymbol::kUnclassified:
      return Color::rgb(0x999999);
  }
  return {};
}

}  // namespace

DiagramSymbol symbolOf(const analysis::Classification& c, bool electric) {
  switch (c.motion) {
    case Motion::kCircular:
    case Motion::kCircularDrift:
      return DiagramSymbol::kCross;
    case Motion::kZigzag1:
      return DiagramSymbol::kDiamond;
    case Motion::kZigzag2:
      return DiagramSymbol::kSquare;
    case Motion::kMotionless:
      return DiagramSymbol::kCircle;
    case Motion::kStraight:
      if (!electric) return DiagramSymbol::kCircle;
      // Moving along E: n parallel to v is n parallel to E.
      return c.elongation == "parallel" ? DiagramSymbol::kTriangleDown : DiagramSymbol::kTriangleUp;
    case Motion::kUnclassified:
      return DiagramSymbol::kUnclassified;
  }
  return DiagramSymbol::kUnclassified;
}

const char* symbolMeaning(DiagramSymbol s, bool electric) {
  switch (s) {
    case DiagramSymbol::kCross:
      return electric ? "circular" : "circular-drift";
    case DiagramSymbol::kDiamond:
      return "zigzag-1";
    case DiagramSymbol::kSquare:
      return "zigzag-2";
    case DiagramSymbol::kCircle:
      return electric ? "motionless" : "straight-falling / motionless";
    case DiagramSymbol::kTriangleUp:
      return "straight, n \u22a5 E";
    case DiagramSymbol::kTriangleDown:
      return "straight, n \u2225 E";
    case DiagramSymbol::kUnclassified:
      return "unclassified";
  }
  return "?";
}

void describePhaseDiagram(const PhaseDiagram& d, const PixelRect& rect, double u, Frame& out) {
  const double left = 112 * u, right = 30 * u, top = 60 * u, bottom = 150 * u;
  const PixelRect plot{rect.x + left, rect.y + top, rect.width - left - right,
                       rect.height - top - bottom};
  // The view's world is the plot in pixels, origin at its lower left.
  View view;
  view.camera.viewport = plot;
  view.camera.pixelsPerUnit = 1;
  view.camera.center = {0.5 * plot.width, 0.5 * plot.height};
  auto toPlot = [&](double x, double y) {
    return Vec2((x - d.x0) / (d.x1 - d.x0) * plot.width, (y - d.y0) / (d.y1 - d.y0) * plot.height);
  };
  const double cellPx =
      std::min(d.cellX / (d.x1 - d.x0) * plot.width, d.cellY / (d.y1 - d.y0) * plot.height);
  const double symbolPx = std::clamp(0.62 * cellPx, 4.0 * u, 16.0 * u);
  for (const DiagramPoint& p : d.points) {
    const std::size_t n = p.symbols.size();
    for (std::size_t j = 0; j < n; ++j) {
      // Coexisting motions side by side within the cell.
      const double shift = n > 1 ? (static_cast<double>(j) - 0.5 * (n - 1)) * 0.45 * cellPx : 0.0;
      const double size = n > 1 ? 0.7 * symbolPx : symbolPx;
      const DiagramSymbol s = p.symbols[j];
      view.shapes.emplace_back(Marker{toPlot(p.x, p.y) + Vec2(shift, 0), markerOf(s),
                                      s == DiagramSymbol::kUnclassified ? 0.4 * size : size,
                                      colorOf(s), 1.4 * u});
    }
  }
  for (const DiagramLine& l : d.lines) {
    std::vector<Vec2> piece;
    auto flush = [&] {
      if (piece.size() > 1) view.shapes.emplace_back(solidLine(piece, l.color, l.widthPx * u));
      piece.clear();
    };
    for (const Vec2& q : l.points) {
      if (!q.allFinite() || q.y() < d.y0 || q.y() > d.y1) {
        flush();
        continue;
      }
      piece.push_back(toPlot(q.x(), q.y()));
    }
    flush();
  }
  view.shapes.emplace_back(
      solidLine({{0, 0}, {plot.width, 0}, {plot.width, plot.height}, {0, plot.height}, {0, 0}},
                palette::kText, 1.5 * u));
  out.views.push_back(std::move(view));

  // Ticks and their labels.
  View ticks = pixelView(rect);
  const auto pixel = toWorld;
  const double tick = 7 * u;
  const double xStep = niceStep(d.x1 - d.x0, 8), yStep = niceStep(d.y1 - d.y0, 6);
  for (double v = std::ceil(d.x0 / xStep - 1e-9) * xStep; v <= d.x1 + 1e-9 * xStep; v += xStep) {
    const Vec2 at(plot.x + (v - d.x0) / (d.x1 - d.x0) * plot.width, plot.y + plot.height);
    ticks.shapes.emplace_back(
        solidLine({pixel(at), pixel(at + Vec2(0, tick))}, palette::kText, 1.5 * u));
    out.labels.push_back({formatNumber(std::abs(v) < 1e-12 ? 0.0 : v, 3),
                          at + Vec2(0, tick + 20 * u), 16 * u, palette::kText, Anchor::kCenter});
  }
  for (double v = std::ceil(d.y0 / yStep - 1e-9) * yStep; v <= d.y1 + 1e-9 * yStep; v += yStep) {
    const Vec2 at(plot.x, plot.y + plot.height - (v - d.y0) / (d.y1 - d.y0) * plot.height);
    ticks.shapes.emplace_back(
        solidLine({pixel(at), pixel(at - Vec2(tick, 0))}, palette::kText, 1.5 * u));
    out.labels.push_back({formatNumber(std::abs(v) < 1e-12 ? 0.0 : v, 3),
                          at + Vec2(-tick - 6 * u, 6 * u), 16 * u, palette::kText, Anchor::kRight});
  }
  out.labels.push_back({d.xLabel,
                        {plot.x + 0.5 * plot.width, plot.y + plot.height + tick + 50 * u},
                        22 * u,
                        palette::kText,
                        Anchor::kCenter});
  out.labels.push_back({d.yLabel,
                        {plot.x - tick - 74 * u, plot.y + 0.5 * plot.height + 8 * u},
                        22 * u,
                        palette::kText,
                        Anchor::kCenter});
  out.labels.push_back({d.title, {plot.x, plot.y - 18 * u}, 18 * u, palette::kText, Anchor::kLeft});

  // Legend: the symbols found, then the lines, in rows under the plot.
  std::set<DiagramSymbol> used;
  for (const DiagramPoint& p : d.points) used.insert(p.symbols.begin(), p.symbols.end());
  double x = plot.x, y = plot.y + plot.height + tick + 90 * u;
  auto advance = [&](double width) {
    x += width;
    if (x > plot.x + plot.width - 200 * u) {
      x = plot.x;
      y += 26 * u;
    }
  };
  for (const DiagramSymbol s : used) {
    ticks.shapes.emplace_back(Marker{pixel({x + 8 * u, y - 5 * u}), markerOf(s),
                                     s == DiagramSymbol::kUnclassified ? 5 * u : 13 * u, colorOf(s),
                                     1.6 * u});
    out.labels.push_back(
        {symbolMeaning(s, d.electric), {x + 22 * u, y}, 15 * u, palette::kText, Anchor::kLeft});
    advance(255 * u);
  }
  for (const DiagramLine& l : d.lines) {
    ticks.shapes.emplace_back(
        solidLine({pixel({x, y - 5 * u}), pixel({x + 22 * u, y - 5 * u})}, l.color, l.widthPx * u));
    out.labels.push_back({l.label, {x + 30 * u, y}, 15 * u, palette::kText, Anchor::kLeft});
    advance(260 * u);
  }
  out.views.push_back(std::move(ticks));
}

}  // namespace spp::frame
