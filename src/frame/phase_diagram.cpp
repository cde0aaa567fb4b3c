#include "frame/phase_diagram.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "frame/figure_axes.h"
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

// Dots 2.5 widths apart, and at least 4 px between a thin line's dots, which
// antialiasing would otherwise join into a solid line.
// Points: dots their own width long, a gap of at least 1.5 pt between them.
double dotPeriod(const DiagramLine& l, const Typesetting& t) {
  return t.px(std::max(2.5 * l.widthPt, l.widthPt + 1.5));
}

}  // namespace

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

DiagramSymbol symbolOf(const analysis::Classification& c, bool byElongation) {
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
      if (!byElongation) return DiagramSymbol::kCircle;
      // Moving along E: n parallel to v is n parallel to E.
      return c.elongation == "parallel" ? DiagramSymbol::kTriangleDown : DiagramSymbol::kTriangleUp;
    case Motion::kUnclassified:
      return DiagramSymbol::kUnclassified;
  }
  return DiagramSymbol::kUnclassified;
}

std::string symbolMeaning(DiagramSymbol s, const PhaseDiagram& d) {
  // The names of those of `candidates` found on the diagram, or of all of
  // them where none was recorded.
  auto namesOf = [&](std::initializer_list<std::pair<Motion, std::string>> candidates) {
    std::string found, all;
    for (const auto& [motion, name] : candidates) {
      all += (all.empty() ? "" : " / ") + name;
      if (d.motions.count(motion)) found += (found.empty() ? "" : " / ") + name;
    }
    return found.empty() ? all : found;
  };
  switch (s) {
    case DiagramSymbol::kCross:
      return namesOf({{Motion::kCircular, "circular"}, {Motion::kCircularDrift, "circular-drift"}});
    case DiagramSymbol::kDiamond:
      return "zigzag-1";
    case DiagramSymbol::kSquare:
      return "zigzag-2";
    case DiagramSymbol::kCircle:
      if (d.straightByElongation) return "motionless";
      return namesOf({{Motion::kStraight, d.straightName}, {Motion::kMotionless, "motionless"}});
    case DiagramSymbol::kTriangleUp:
      return d.straightName + ", n \u22a5 " + d.fieldSymbol;
    case DiagramSymbol::kTriangleDown:
      return d.straightName + ", n \u2225 " + d.fieldSymbol;
    case DiagramSymbol::kUnclassified:
      return "unclassified";
  }
  return "?";
}

namespace {

Polyline lineShape(const DiagramLine& l, std::vector<Vec2> points, const Typesetting& t) {
  return l.dotted ? dottedLine(std::move(points), l.color, t.px(l.widthPt), dotPeriod(l, t))
                  : solidLine(std::move(points), l.color, t.px(l.widthPt));
}

// The legend: the symbols found, then the lines, then what paired symbols mean.
std::vector<LegendEntry> diagramLegend(const PhaseDiagram& d, const Typesetting& t) {
  std::set<DiagramSymbol> used;
  bool paired = false;
  for (const DiagramPoint& p : d.points) {
    used.insert(p.symbols.begin(), p.symbols.end());
    paired = paired || p.symbols.size() > 1;
  }
  std::vector<LegendEntry> legend;
  for (const DiagramSymbol s : used) {
    const Marker m{Vec2::Zero(), markerOf(s), t.px(s == DiagramSymbol::kUnclassified ? 2.5 : 6),
                   colorOf(s), t.px(0.75)};
    legend.push_back(markerEntry(m, symbolMeaning(s, d)));
  }
  std::vector<const DiagramLine*> listed;
  for (const DiagramLine& l : d.lines) {
    if (l.label.empty()) continue;
    // A line drawn in pieces (zigzag-2's two torus lines, one at each end of
    // its band) is named once: the same words in the same style.
    const bool named = std::any_of(listed.begin(), listed.end(), [&](const DiagramLine* o) {
      return o->label == l.label && o->color == l.color && o->widthPt == l.widthPt &&
             o->dotted == l.dotted;
    });
    if (named) continue;
    listed.push_back(&l);
    // The sample in the line's own dash and width, so a dotted h* is not read as h_H.
    legend.push_back(lineEntry(lineShape(l, {}, t), l.label));
  }
  if (paired) {
    legend.push_back(
        noteEntry("paired half-size symbols: the initial states reach different "
                  "motions (coexistence)"));
  }
  return legend;
}

AxisSpec xAxis(const PhaseDiagram& d) {
  return {d.x0, d.x1, niceTicks(d.x0, d.x1, 6), d.xLabel, d.xLabels};
}
AxisSpec yAxis(const PhaseDiagram& d) {
  return {d.y0, d.y1, niceTicks(d.y0, d.y1, 6), d.yLabel, d.yLabels};
}

}  // namespace

int diagramLegendRows(const PhaseDiagram& d, const PixelRect& rect, const Typesetting& t) {
  const AxesLayout layout;
  const Margins margins =
      axesMargins(xAxis(d), yAxis(d), titleLines(d.title, rect, layout, t), layout, t);
  return legendRows(diagramLegend(d, t), rect.width - margins.left - t.px(layout.edge), layout, t);
}

void describePhaseDiagram(const PhaseDiagram& d, const PixelRect& rect, const Typesetting& t,
                          Frame& out) {
  const AxesLayout layout;
  const std::vector<LegendEntry> legend = diagramLegend(d, t);
  const AxisSpec x = xAxis(d), y = yAxis(d);
  const Margins margins = axesMargins(x, y, titleLines(d.title, rect, layout, t), layout, t);
  const double left = rect.x + margins.left, right = rect.x + rect.width - t.px(layout.edge);
  const int rows = std::max(d.legendRows, legendRows(legend, right - left, layout, t));
  const PixelRect plot = plotArea(rect, margins, roomForRows(rows, layout, t));
  View view = plotView(plot);
  auto toPlot = [&](double px, double py) {
    return Vec2((px - d.x0) / (d.x1 - d.x0) * plot.width,
                (py - d.y0) / (d.y1 - d.y0) * plot.height);
  };
  // Symbols are drawn whole at the plot's edges: in a view of the same map
  // over the whole figure.
  View symbols{view.camera.over(rect), {}};
  const double cellPx =
      std::min(d.cellX / (d.x1 - d.x0) * plot.width, d.cellY / (d.y1 - d.y0) * plot.height);
  const double symbolPx = std::clamp(0.62 * cellPx, t.px(2), t.px(layout.markerRoom * 2));
  for (const DiagramPoint& p : d.points) {
    const std::size_t n = p.symbols.size();
    for (std::size_t j = 0; j < n; ++j) {
      // Coexisting motions side by side within the cell.
      const double shift = n > 1 ? (static_cast<double>(j) - 0.5 * (n - 1)) * 0.45 * cellPx : 0.0;
      const double size = n > 1 ? 0.7 * symbolPx : symbolPx;
      const DiagramSymbol s = p.symbols[j];
      symbols.shapes.emplace_back(Marker{toPlot(p.x, p.y) + Vec2(shift, 0), markerOf(s),
                                         s == DiagramSymbol::kUnclassified ? 0.4 * size : size,
                                         colorOf(s), t.px(0.6)});
    }
  }
  for (const DiagramLine& l : d.lines) {
    std::vector<Vec2> piece;
    auto flush = [&] {
      if (piece.size() > 1) view.shapes.emplace_back(lineShape(l, piece, t));
      piece.clear();
    };
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Vec2& q = l.points[i];
      if (!q.allFinite() || q.y() < d.y0 || q.y() > d.y1 || q.x() < d.x0 || q.x() > d.x1) {
        flush();
        continue;
      }
      piece.push_back(toPlot(q.x(), q.y()));
      if (l.segments && piece.size() == 2) flush();
    }
    flush();
  }
  // The frame over the lines, under the symbols, its stroke not cut by the plot's edge.
  symbols.shapes.insert(symbols.shapes.begin(),
                        plotFrame({0, 0}, {plot.width, plot.height}, layout, t));
  out.views.push_back(std::move(view));
  out.views.push_back(std::move(symbols));

  describeSurround(plot, rect, margins, x, y, d.title, "", legend, layout, t, out);
}

}  // namespace spp::frame
