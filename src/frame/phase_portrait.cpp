#include "frame/phase_portrait.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "frame/figure_axes.h"
#include "frame/palette.h"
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
// Opaque: drawn first, under everything, so that neighbouring boxes show no seam.
constexpr Color kUndefinedShade = Color::rgb(0xe3e3e3);

// Where the reduced equations have no real solution (no non-negative speed
// solves the cubic): shaded, on a grid fine enough to show the region's
// shape, as one box per run of cells in a column (phi index, first and end
// psi index).
struct UndefinedRun {
  int column, from, to;
};
constexpr int kShadeColumns = 256, kShadeRows = 128;

std::vector<UndefinedRun> undefinedRuns(const PhasePortrait& p) {
  std::vector<UndefinedRun> runs;
  if (!p.flow) return runs;
  for (int i = 0; i < kShadeColumns; ++i) {
    int runStart = -1;
    for (int k = 0; k <= kShadeRows; ++k) {
      const double phi = (i + 0.5) * kTwoPi / kShadeColumns, psi = (k + 0.5) * kPi / kShadeRows;
      const bool undefined = k < kShadeRows && !p.flow(phi, psi).allFinite();
      if (undefined && runStart < 0) runStart = k;
      if (!undefined && runStart >= 0) {
        runs.push_back({i, runStart, k});
        runStart = -1;
      }
    }
  }
  return runs;
}

// Each box half a pixel wider on every side: neighbours overlap where their
// feathered edges would otherwise leave a lighter seam (and in SVG viewers).
void shadeUndefined(const std::vector<UndefinedRun>& runs, const Camera& camera, View& view) {
  const Vec2 pad(0.5 / camera.pixelsPerUnit, 0.5 / (camera.pixelsPerUnit * camera.yScale));
  for (const UndefinedRun& r : runs) {
    view.shapes.emplace_back(
        Box{Vec2(r.column * kTwoPi / kShadeColumns, r.from * kPi / kShadeRows) - pad,
            Vec2((r.column + 1) * kTwoPi / kShadeColumns, r.to * kPi / kShadeRows) + pad,
            kUndefinedShade});
  }
}

// Arrows of the normalised flow on a grid: where the motion goes, not how
// fast, in the plot's own pixels (its axes may have different scales).
void directionField(const PhasePortrait& p, const Camera& camera, View& view, double u) {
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
                                     .widthPx = 1.2 * u,
                                     .headLengthPx = 7.0 * u,
                                     .headWidthPx = 6.0 * u});
    }
  }
}

// The zero sets of F and G by marching squares. Cells where the flow is large
// are skipped: a sign change there is a pole (s = 0, tan 2psi), not a zero.
void nullclines(const PhasePortrait& p, View& view, double u) {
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
            const double t = a / (a - b);
            crossings.push_back(corner[e] + t * (corner[(e + 1) % 4] - corner[e]));
          }
        }
        for (std::size_t s = 0; s + 1 < crossings.size(); s += 2) {
          view.shapes.emplace_back(solidLine({crossings[s], crossings[s + 1]},
                                             colors[static_cast<std::size_t>(c)], 1.5 * u));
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
// every kArrowSpacing pixels of the curve, and none within half that of one
// already placed, so that an orbit traced many times over the run carries
// each arrow once.
constexpr double kArrowSpacing = 420;
constexpr double kArrowHead = 12;

void directionArrows(const std::vector<std::vector<Vec2>>& pieces, const Camera& camera,
                     const Color& color, double widthPx, double u, View& view) {
  std::vector<Vec2> placed;  // in pixels
  const double spacing = kArrowSpacing * u, head = kArrowHead * u;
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

AxesLayout portraitLayout() {
  AxesLayout l;
  l.left = 74;
  l.right = 16;
  l.top = 34;
  l.bottom = 72;  // x tick labels and the axis label; the rest is added below
  l.yLabelShift = 44;
  return l;
}

AxisSpec angleAxis(double to, int quarters, const char* label) {
  AxisSpec axis{0.0, to, {}, label};
  for (int k = 0; k <= quarters; ++k) axis.ticks.push_back({k * kPi / 2, kPhiTicks[k]});
  return axis;
}

Marker fixedPointMark(analysis::Stability s, double u) {
  return {.center = Vec2::Zero(),
          .kind = markerOf(s),
          .sizePx = 11 * u,
          .color = palette::kText,
          .strokePx = 1.8 * u};
}

// The legend: the fixed points' marks, the attractors by name, the
// nullclines, the shaded region.
std::vector<LegendEntry> portraitLegend(const PhasePortrait& p, bool undefined, double u) {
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
    if (shown) legend.push_back(markerEntry(fixedPointMark(stability, u), name));
  }
  for (const PhaseCurve& c : p.curves) {
    if (!c.label.empty())
      legend.push_back(lineEntry(solidLine({}, c.color, c.widthPx * u), c.label));
  }
  if (p.flow && p.nullclines) {
    legend.push_back(lineEntry(solidLine({}, kNullclineF, 1.5 * u), "F = 0 (d\u03c6/dt = 0)"));
    legend.push_back(lineEntry(solidLine({}, kNullclineG, 1.5 * u), "G = 0 (d\u03c8/dt = 0)"));
  }
  if (undefined) {
    legend.push_back(
        boxEntry(kUndefinedShade, "no real speed: the reduced equations are undefined"));
  }
  return legend;
}

}  // namespace

int portraitLegendRows(const PhasePortrait& p, const PixelRect& rect, double u) {
  const bool undefined = !undefinedRuns(p).empty();
  const AxesLayout layout = portraitLayout();
  return legendRows(portraitLegend(p, undefined, u), rect.width - (layout.left + layout.right) * u,
                    layout, u);
}

void describePhasePortrait(const PhasePortrait& p, const PixelRect& rect, double u, Frame& out) {
  const AxesLayout layout = portraitLayout();
  // Shaded where the flow has no value: known before the legend is laid out.
  const std::vector<UndefinedRun> shaded = undefinedRuns(p);
  const bool undefined = !shaded.empty();
  const std::vector<LegendEntry> legend = portraitLegend(p, undefined, u);
  const double width = rect.width - (layout.left + layout.right) * u;
  const int rows = std::max(p.legendRows, legendRows(legend, width, layout, u));
  const double below =
      (p.subtitle.empty() ? 0 : layout.legendRowHeight) + rows * layout.legendRowHeight;
  View view;
  PixelRect plot;
  if (p.aspect > 0) {
    plot = equalScalePlot(rect, layout, u, below * u, p.aspect, 1.0, view.camera.pixelsPerUnit);
  } else {
    plot = plotArea(rect, layout, u, below * u);
  }
  view.camera.viewport = plot;
  view.camera.center = {kPi, 0.5 * kPi};
  view.camera.pixelsPerUnit = plot.width / kTwoPi;
  view.camera.yScale = (plot.height / kPi) / view.camera.pixelsPerUnit;

  shadeUndefined(shaded, view.camera, view);
  if (p.flow && p.directionField) directionField(p, view.camera, view, u);
  if (p.flow && p.nullclines) nullclines(p, view, u);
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
                                      .sizePx = 9 * u,
                                      .color = c.color,
                                      .strokePx = 0});
      continue;
    }
    for (const std::vector<Vec2>& piece : pieces)
      view.shapes.emplace_back(solidLine(piece, c.color, c.widthPx * u));
    directionArrows(pieces, view.camera, c.color, c.widthPx * u, u, view);
  }
  // The frame, over the curves.
  view.shapes.emplace_back(plotFrame({0, 0}, {kTwoPi, kPi}, layout, u));
  // Marks that stand on the plot's edges are drawn whole, over the frame: in
  // a view of the same map over the whole panel.
  View marks{view.camera.over(rect), {}};
  // A point on an edge of the periodic plot stands on the opposite edge too.
  for (const analysis::PhaseFixedPoint& f : p.fixedPoints) {
    for (const double phi : {f.phi, f.phi + kTwoPi}) {
      for (const double psi : {f.psi, f.psi + kPi}) {
        if ((phi > kTwoPi && f.phi > 1e-9) || (psi > kPi && f.psi > 1e-9)) continue;
        Marker m = fixedPointMark(f.stability, u);
        m.center = {phi, psi};
        marks.shapes.emplace_back(m);
      }
    }
  }
  if (p.current) {
    const Vec2 now(model::wrap(p.current->x(), kTwoPi), model::wrap(p.current->y(), kPi));
    marks.shapes.emplace_back(Marker{.center = now,
                                     .kind = Marker::Kind::kFilledCircle,
                                     .sizePx = 11 * u,
                                     .color = palette::kVelocity,
                                     .strokePx = 0});
  }
  out.views.push_back(std::move(view));
  out.views.push_back(std::move(marks));

  View ticks = pixelView(rect);
  describeAxes(plot, angleAxis(kTwoPi, 4, "\u03c6"), angleAxis(kPi, 2, "\u03c8"), layout, u, ticks,
               out);
  describeTitle(p.panelLabel.empty() ? p.title : p.panelLabel + " " + p.title, plot, layout, u,
                out);
  double y = plot.y + plot.height + (layout.tickLength + layout.xLabelDrop) * u +
             layout.legendRowHeight * u;
  if (!p.subtitle.empty()) {
    Label line{.text = p.subtitle,
               .position = {plot.x, y},
               .sizePx = layout.legendSize * u,
               .color = palette::kSubtleText,
               .anchor = Anchor::kLeft};
    line.maxWidthPx = rect.x + rect.width - plot.x;
    out.labels.push_back(std::move(line));
    y += layout.legendRowHeight * u;
  }
  describeLegendRows(legend, {plot.x, y}, rect.x + rect.width - layout.right * u, layout, u, ticks,
                     out);
  out.views.push_back(std::move(ticks));
}

}  // namespace spp::frame
