#include "frame/phase_portrait.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "frame/figure_axes.h"
#include "frame/palette.h"
#include "frame/region_outline.h"
#include "frame/shapes.h"
#include "model/angles.h"
#include "model/reduced_model.h"

namespace spp::frame {
namespace {

using model::kPi;
using model::kTwoPi;

const char* const kPhiTicks[] = {"0", "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0"};

// Not among the curves' colours.
constexpr Color kNullclineF = Color::rgb(0x8c8c8c);
constexpr Color kNullclineG = Color::rgb(0xcc79a7);
// Opaque: drawn first, under everything.
constexpr Color kUndefinedShade = Color::rgb(0xe3e3e3);
// Points.
constexpr double kNullclineWidth = 0.75, kFixedPointSize = 5.5;

// Where the reduced equations have no real solution (no non-negative speed
// solves the cubic): its outline, as rings to fill, found on a grid fine
// enough for the region's shape and placed by bisection between the grid's
// nodes (frame/region_outline.h), one cell beyond the plot so that the view
// clips it at the edges.
constexpr int kShadeColumns = 128, kShadeRows = 64;

std::vector<std::vector<Vec2>> undefinedRegion(const PhasePortrait& p) {
  if (!p.flow) return {};
  const double dx = kTwoPi / kShadeColumns, dy = kPi / kShadeRows;
  return regionOutline([&](double phi, double psi) { return !p.flow(phi, psi).allFinite(); },
                       {-dx, -dy}, {kTwoPi + dx, kPi + dy}, kShadeColumns + 2, kShadeRows + 2);
}

// Arrows of the normalised flow on a grid: where the motion goes, not how
// fast, in the plot's own pixels (its axes may have different scales).
void directionField(const PhasePortrait& p, const Camera& camera, View& view,
                    const Typesetting& t) {
  const int nx = 20, ny = 10;
  const double sx = camera.pixelsPerUnit, sy = camera.pixelsPerUnit * camera.yScale;
  const double cellPx = std::min(kTwoPi / nx * sx, kPi / ny * sy);
  const Color gray = Color::rgb(0xa8a8a8);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < ny; ++k) {
      const Vec2 at((i + 0.5) * kTwoPi / nx, (k + 0.5) * kPi / ny);
      const Eigen::Vector2d f = p.flow(at.x(), at.y());
      if (!f.allFinite()) continue;
      Vec2 d(f.x() * sx, f.y() * sy);
      if (d.norm() < 1e-12) continue;
      d = d.normalized() * (0.32 * cellPx);  // half the arrow, pixels
      const Vec2 half(d.x() / sx, d.y() / sy);
      view.shapes.emplace_back(Arrow{.from = at - half,
                                     .to = at + half,
                                     .color = gray,
                                     .widthPx = t.px(0.5),
                                     .headLengthPx = t.px(2.8),
                                     .headWidthPx = t.px(2.4)});
    }
  }
}

// The zero sets of F and G by marching squares. Cells where the flow is large
// are skipped: a sign change there is a pole (s = 0, tan 2psi), not a zero.
void nullclines(const PhasePortrait& p, View& view, const Typesetting& t) {
  const int nx = 256, ny = 128;
  std::vector<Eigen::Vector2d> grid(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  auto at = [&](int i, int k) -> Eigen::Vector2d& {
    return grid[static_cast<std::size_t>(k * (nx + 1) + i)];
  };
  for (int i = 0; i <= nx; ++i) {
    for (int k = 0; k <= ny; ++k) at(i, k) = p.flow(i * kTwoPi / nx, k * kPi / ny);
  }
  const std::array<Color, 2> colors = {kNullclineF, kNullclineG};
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < ny; ++k) {
        const double v[4] = {at(i, k)[c], at(i + 1, k)[c], at(i + 1, k + 1)[c], at(i, k + 1)[c]};
        bool finite = true;
        double largest = 0;
        for (double x : v) {
          finite = finite && std::isfinite(x);
          largest = std::max(largest, std::abs(x));
        }
        if (!finite || largest > 5.0) continue;
        const Vec2 corner[4] = {{i * kTwoPi / nx, k * kPi / ny},
                                {(i + 1) * kTwoPi / nx, k * kPi / ny},
                                {(i + 1) * kTwoPi / nx, (k + 1) * kPi / ny},
                                {i * kTwoPi / nx, (k + 1) * kPi / ny}};
        std::vector<Vec2> crossings;
        for (int e = 0; e < 4; ++e) {
          const double a = v[e], b = v[(e + 1) % 4];
          if ((a < 0) != (b < 0)) {
            const double along = a / (a - b);
            crossings.push_back(corner[e] + along * (corner[(e + 1) % 4] - corner[e]));
          }
        }
        for (std::size_t s = 0; s + 1 < crossings.size(); s += 2) {
          view.shapes.emplace_back(solidLine({crossings[s], crossings[s + 1]},
                                             colors[static_cast<std::size_t>(c)],
                                             t.px(kNullclineWidth)));
        }
      }
    }
  }
}

Marker::Kind markerOf(analysis::Stability s) {
  switch (s) {
    case analysis::Stability::kStable:
      return Marker::Kind::kFilledSquare;
    case analysis::Stability::kSaddle:
      return Marker::Kind::kCross;
    case analysis::Stability::kUnstable:
    case analysis::Stability::kNeutral:
      return Marker::Kind::kOpenCircle;
  }
  return Marker::Kind::kOpenCircle;
}

}  // namespace

Color curveColor(std::size_t i) {
  static constexpr std::array<Color, 5> colors = {Color::rgb(0x0072b2), Color::rgb(0xd55e00),
                                                  Color::rgb(0x009e73), Color::rgb(0xe69f00),
                                                  Color::rgb(0x56b4e9)};
  return colors[i % colors.size()];
}

PhasePortrait reducedEquationsPortrait(const model::Parameters& parameters,
                                       const PortraitElements& show) {
  const model::ReducedModel reduced(parameters);
  PhasePortrait p;
  if (show.fixedPoints) p.fixedPoints = analysis::findPhaseFixedPoints(reduced);
  p.flow = [reduced](double phi, double psi) { return reduced.flow(phi, psi); };
  p.directionField = show.directionField;
  p.nullclines = show.nullclines;
  p.aspect = show.aspect;
  return p;
}

std::vector<std::vector<Vec2>> foldOntoTorus(const std::vector<Vec2>& points) {
  std::vector<std::vector<Vec2>> pieces;
  std::vector<Vec2> piece;
  Vec2 previous;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p(model::wrap(points[i].x(), kTwoPi), model::wrap(points[i].y(), kPi));
    // A jump of more than half a period between samples is a wrap.
    if (i > 0 &&
        (std::abs(p.x() - previous.x()) > kPi || std::abs(p.y() - previous.y()) > 0.5 * kPi)) {
      if (piece.size() > 1) pieces.push_back(std::move(piece));
      piece.clear();
    }
    piece.push_back(p);
    previous = p;
  }
  if (piece.size() > 1) pieces.push_back(std::move(piece));
  return pieces;
}

namespace {

// The portrait's place in its panel: room for the title above, tick labels
// and axis labels left and below, then the parameters and the legend.
// Arrowheads along an attractor, the way it runs (the curve's points are in
// time order), as the paper's Figs 3, 8 and 10 show the sense of motion: one
// every kArrowSpacing points of the curve, and none within half that of one
// already placed, so that an orbit traced many times over the run carries
// each arrow once.
constexpr double kArrowSpacing = 150;  // points
constexpr double kArrowHead = 4.5;

void directionArrows(const std::vector<std::vector<Vec2>>& pieces, const Camera& camera,
                     const Color& color, double widthPx, const Typesetting& t, View& view) {
  std::vector<Vec2> placed;  // in pixels
  const double spacing = t.px(kArrowSpacing), head = t.px(kArrowHead);
  double travelled = 0.5 * spacing;  // the first arrow half a spacing in
  for (const std::vector<Vec2>& piece : pieces) {
    for (std::size_t i = 1; i + 1 < piece.size(); ++i) {
      const Vec2 at = camera.toPixels(piece[i]);
      travelled += (at - camera.toPixels(piece[i - 1])).norm();
      if (travelled < spacing) continue;
      const Vec2 along = camera.toPixels(piece[i + 1]) - camera.toPixels(piece[i - 1]);
      if (along.norm() == 0.0) continue;
      bool near = false;
      for (const Vec2& q : placed) near = near || (q - at).norm() < 0.5 * spacing;
      if (near) continue;
      travelled = 0;
      placed.push_back(at);
      const Vec2 d = along.normalized();
      view.shapes.emplace_back(Arrow{.from = camera.toWorld(at - head * d),
                                     .to = camera.toWorld(at + head * d),
                                     .color = color,
                                     .widthPx = widthPx,
                                     .headLengthPx = head,
                                     .headWidthPx = 0.8 * head,
                                     .doubleHeaded = false});
    }
  }
}

AxisSpec angleAxis(double to, int quarters, const char* label) {
  AxisSpec axis{0.0, to, {}, label};
  for (int k = 0; k <= quarters; ++k) axis.ticks.push_back({k * kPi / 2, kPhiTicks[k]});
  return axis;
}

Marker fixedPointMark(analysis::Stability s, const Typesetting& t) {
  return {.center = Vec2::Zero(),
          .kind = markerOf(s),
          .sizePx = t.px(kFixedPointSize),
          .color = palette::kText,
          .strokePx = t.px(0.75)};
}

// The legend: the fixed points' marks, the attractors by name, the
// nullclines, the shaded region.
std::vector<LegendEntry> portraitLegend(const PhasePortrait& p, bool undefined,
                                        const Typesetting& t) {
  std::vector<LegendEntry> legend;
  // The kinds of fixed point the plot shows, and only those (a neutral one
  // has the unstable one's mark).
  using analysis::Stability;
  const std::pair<Stability, const char*> kinds[] = {{Stability::kStable, "stable"},
                                                     {Stability::kUnstable, "unstable"},
                                                     {Stability::kSaddle, "saddle"}};
  for (const auto& [kind, name] : kinds) {
    // A copy: clang 14 cannot capture a structured binding in a lambda.
    const Stability stability = kind;
    const bool shown = std::any_of(p.fixedPoints.begin(), p.fixedPoints.end(),
                                   [&](const analysis::PhaseFixedPoint& f) {
                                     return markerOf(f.stability) == markerOf(stability);
                                   });
    if (shown) legend.push_back(markerEntry(fixedPointMark(stability, t), name));
  }
  for (const PhaseCurve& c : p.curves) {
    if (!c.label.empty())
      legend.push_back(lineEntry(solidLine({}, c.color, t.px(c.widthPt)), c.label));
  }
  if (p.flow && p.nullclines) {
    legend.push_back(
        lineEntry(solidLine({}, kNullclineF, t.px(kNullclineWidth)), "F = 0 (d\u03c6/dt = 0)"));
    legend.push_back(
        lineEntry(solidLine({}, kNullclineG, t.px(kNullclineWidth)), "G = 0 (d\u03c8/dt = 0)"));
  }
  if (undefined) {
    legend.push_back(
        boxEntry(kUndefinedShade, "no real speed: the reduced equations are undefined"));
  }
  return legend;
}

std::string titleOf(const PhasePortrait& p) {
  if (p.panelLabel.empty()) return p.title;
  return p.title.empty() ? p.panelLabel : p.panelLabel + " " + p.title;
}

AxisSpec phiAxis(const PhasePortrait& p) {
  AxisSpec a = angleAxis(kTwoPi, 4, "\u03c6");
  a.labelled = p.xLabels;
  return a;
}
AxisSpec psiAxis(const PhasePortrait& p) {
  AxisSpec a = angleAxis(kPi, 2, "\u03c8");
  a.labelled = p.yLabels;
  return a;
}

int rowsFor(const PhasePortrait& p, const std::vector<LegendEntry>& legend, const PixelRect& rect,
            const Typesetting& t) {
  const AxesLayout layout;
  const Margins m =
      axesMargins(phiAxis(p), psiAxis(p), titleLines(titleOf(p), rect, layout, t), layout, t);
  return legendRows(legend, rect.width - m.left - t.px(layout.edge), layout, t);
}

}  // namespace

int portraitLegendRows(const PhasePortrait& p, const PixelRect& rect, const Typesetting& t) {
  return rowsFor(p, portraitLegend(p, !undefinedRegion(p).empty(), t), rect, t);
}

void describePhasePortrait(const PhasePortrait& p, const PixelRect& rect, const Typesetting& t,
                           Frame& out) {
  const AxesLayout layout;
  // Shaded where the flow has no value: known before the legend is laid out.
  std::vector<std::vector<Vec2>> shaded = undefinedRegion(p);
  const bool undefined = !shaded.empty();
  const std::vector<LegendEntry> legend = portraitLegend(p, undefined, t);
  const std::string title = titleOf(p);
  const Margins margins =
      axesMargins(phiAxis(p), psiAxis(p), titleLines(title, rect, layout, t), layout, t);
  const int rows = std::max(p.legendRows, rowsFor(p, legend, rect, t));
  const double below = roomForRows(rows + (p.subtitle.empty() ? 0 : 1), layout, t);
  View view;
  PixelRect plot;
  if (p.aspect > 0) {
    plot = equalScalePlot(rect, margins, below, p.aspect, 1.0, view.camera.pixelsPerUnit);
  } else {
    plot = plotArea(rect, margins, below);
  }
  view.camera.viewport = plot;
  view.camera.center = {kPi, 0.5 * kPi};
  view.camera.pixelsPerUnit = plot.width / kTwoPi;
  view.camera.yScale = (plot.height / kPi) / view.camera.pixelsPerUnit;

  if (undefined) view.shapes.emplace_back(Polygon{std::move(shaded), kUndefinedShade});
  if (p.flow && p.directionField) directionField(p, view.camera, view, t);
  if (p.flow && p.nullclines) nullclines(p, view, t);
  for (const PhaseCurve& c : p.curves) {
    const std::vector<std::vector<Vec2>> pieces = foldOntoTorus(c.points);
    double extent = 0;
    for (const auto& piece : pieces) {
      for (const Vec2& q : piece) extent = std::max(extent, (q - piece.front()).norm());
    }
    // An attractor that is a point (a straight motion) is drawn as a dot.
    if (extent < 1e-6 && !c.points.empty()) {
      const Vec2 at(model::wrap(c.points.back().x(), kTwoPi),
                    model::wrap(c.points.back().y(), kPi));
      view.shapes.emplace_back(Marker{.center = at,
                                      .kind = Marker::Kind::kFilledCircle,
                                      .sizePx = t.px(4.5),
                                      .color = c.color,
                                      .strokePx = 0});
      continue;
    }
    for (const std::vector<Vec2>& piece : pieces)
      view.shapes.emplace_back(solidLine(piece, c.color, t.px(c.widthPt)));
    directionArrows(pieces, view.camera, c.color, t.px(c.widthPt), t, view);
  }
  // Marks that stand on the plot's edges are drawn whole, over the frame: in
  // a view of the same map over the whole panel. The frame first, over the
  // curves, its stroke not cut by the plot's edge.
  View marks{view.camera.over(rect), {}};
  marks.shapes.emplace_back(plotFrame({0, 0}, {kTwoPi, kPi}, layout, t));
  // A point on an edge of the periodic plot stands on the opposite edge too.
  for (const analysis::PhaseFixedPoint& f : p.fixedPoints) {
    for (const double phi : {f.phi, f.phi + kTwoPi}) {
      for (const double psi : {f.psi, f.psi + kPi}) {
        if ((phi > kTwoPi && f.phi > 1e-9) || (psi > kPi && f.psi > 1e-9)) continue;
        Marker m = fixedPointMark(f.stability, t);
        m.center = {phi, psi};
        marks.shapes.emplace_back(m);
      }
    }
  }
  if (p.current) {
    const Vec2 now(model::wrap(p.current->x(), kTwoPi), model::wrap(p.current->y(), kPi));
    marks.shapes.emplace_back(Marker{.center = now,
                                     .kind = Marker::Kind::kFilledCircle,
                                     .sizePx = t.px(kFixedPointSize),
                                     .color = palette::kVelocity,
                                     .strokePx = 0});
  }
  out.views.push_back(std::move(view));
  out.views.push_back(std::move(marks));

  describeSurround(plot, rect, margins, phiAxis(p), psiAxis(p), title, p.subtitle, legend, layout,
                   t, out);
}

}  // namespace spp::frame
