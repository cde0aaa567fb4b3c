#include "frame/trace_figure.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "frame/body.h"
#include "frame/figure_axes.h"
#include "frame/force_glyph.h"
#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"
#include "model/forces.h"

namespace spp::frame {
namespace {

// How the elements are sized and spread (traceChoices):
// - the body's radius is a fixed share of the path's larger extent, so that
//   a snapshot reads at any zoom (about 11 px of radius in a plot 1000 px
//   across) and keeps its size relative to the path's loops;
// - snapshots stand at even time steps, as many as the path's length holds
//   with about three reaches of a snapshot (its long axis, 1.3 semi-major
//   axes each side) between neighbours, so that neighbours along the path do
//   not touch; at least 3 (a straight motion shows several), at most 14
//   (loops that cross stay readable);
// - arrows at even arc-length intervals, an odd number k between two
//   snapshots (so that none falls on one where the speed is even), k the
//   smallest that keeps them at most a third of the extent apart.
constexpr double kBodyShare = 1.0 / 45.0;
constexpr double kSnapshotGap = 3.0;
constexpr int kMinSnapshots = 3, kMaxSnapshots = 14;
constexpr double kArrowSpacingShare = 1.0 / 3.0;
constexpr double kRestExtent = 1e-3;

// Points (frame/figure_axes.h): a column to the right of the plot for the
// forces.
constexpr double kKeyGap = 6, kKeyWidth = 30, kKeyCell = 24, kKeyLabelDrop = 9, kKeyRowGap = 6;
// The automatic size of a figure sized in pixels: the plot's longer side,
// its shorter side at least this share of it, and the figure at least this
// wide for its captions.
constexpr double kPlotLongSide = 450, kMinPlotShare = 0.35, kMinFigureWidth = 380;
constexpr double kMaxHeightOverWidth = 1.3;

AxesLayout traceLayout(bool forces) {
  AxesLayout l;
  if (forces) l.rightReserve = kKeyGap + kKeyWidth;
  return l;
}

// Ticks over [from, to] with as many digits as tell them apart: a fall far
// from the origin is labelled -1425, -1430, not -1.43e+03 twice.
AxisSpec lengthAxis(double from, double to, double targetCount, const char* label) {
  const double step = niceStep(to - from, targetCount);
  const double largest = std::max({std::abs(from), std::abs(to), step});
  // Every integer digit too: %g would write 950 to two digits as 9.5e+02.
  const double magnitude = std::floor(std::log10(largest));
  const int digits = std::max({1, static_cast<int>(magnitude - std::floor(std::log10(step))) + 1,
                               static_cast<int>(magnitude) + 1});
  return {from, to, niceTicks(from, to, targetCount, digits), label};
}

bool hasForces(const TraceFigure& t) { return !model::activeForces(t.caption.parameters).empty(); }

// The snapshots' sample indices: at even time steps, first and last included.
std::vector<std::size_t> snapshotIndices(std::size_t samples, int count) {
  std::vector<std::size_t> out;
  if (samples == 0 || count <= 0) return out;
  if (count == 1) return {samples - 1};
  for (int k = 0; k < count; ++k) {
    out.push_back(static_cast<std::size_t>(
        std::lround(static_cast<double>(k) * static_cast<double>(samples - 1) / (count - 1))));
  }
  return out;
}

Vec2 positionOf(const simulation::Sample& s) { return {s.x, s.y}; }

BodyShape snapshotShape(const simulation::Sample& s, double radius, double deformationScale) {
  return bodyShape(s.polar.s, s.polar.theta, radius, deformationScale);
}

// The world the plot must show: the path, every snapshot whole, and a margin.
struct TraceBox {
  Vec2 lo, hi;
  Vec2 size() const { return hi - lo; }
  Vec2 centre() const { return 0.5 * (lo + hi); }
};

struct Plan {
  TraceChoices choices;
  std::vector<std::size_t> snapshots;
  TraceBox box;
};

Plan plan(const TraceFigure& t) {
  Plan p;
  p.choices = traceChoices(t);
  p.snapshots = snapshotIndices(t.samples.size(), p.choices.snapshots);
  if (t.samples.empty()) {
    p.box = {{-1, -1}, {1, 1}};
    return p;
  }
  Vec2 lo = positionOf(t.samples.front()), hi = lo;
  for (const simulation::Sample& s : t.samples) {
    lo = lo.cwiseMin(positionOf(s));
    hi = hi.cwiseMax(positionOf(s));
  }
  for (const std::size_t i : p.snapshots) {
    const simulation::Sample& s = t.samples[i];
    const double reach =
        kAxisReach * snapshotShape(s, p.choices.bodyRadius, t.deformationScale).semiMajor;
    lo = lo.cwiseMin(positionOf(s) - Vec2(reach, reach));
    hi = hi.cwiseMax(positionOf(s) + Vec2(reach, reach));
  }
  const double margin = 0.04 * (hi - lo).maxCoeff();
  p.box = {lo - Vec2(margin, margin), hi + Vec2(margin, margin)};
  return p;
}

// The plot's place: the figure's rect after the margins, the parameter line
// under it (where there is one). Whole pixels, so that the frame's edges
// fall on the same pixels as the viewport's.
PixelRect tracePlot(const PixelRect& rect, const Margins& m, double below) {
  const PixelRect r = plotArea(rect, m, below);
  const double x = std::ceil(r.x), y = std::ceil(r.y);
  return {x, y, std::max(1.0, std::floor(r.x + r.width) - x),
          std::max(1.0, std::floor(r.y + r.height) - y)};
}

// The forces, each once, in a column right of the plot: an arrow along a
// force on v, double-headed lines along the axis of a tensor on S (it does
// not change with the sign of E), each with its strength under it.
void describeForces(const model::Parameters& p, const PixelRect& plot, const Typesetting& t,
                    View& marks, Frame& out) {
  const std::vector<const model::ForceField*> forces = model::activeForces(p);
  const double side = t.px(kKeyCell), x = plot.x + plot.width + t.px(kKeyGap);
  double top = plot.y;
  for (const model::ForceField* f : forces) {
    const double strength = f->strengthIn(p);
    const Vec2 centre = toWorld({x + 0.5 * t.px(kKeyWidth), top + 0.5 * side});
    if (f->actsOnVelocity()) {
      const Vec2 along = forceDirection(*f, strength);
      const double l = 0.8 * side;
      marks.shapes.emplace_back(Arrow{.from = centre - 0.5 * l * along,
                                      .to = centre + 0.5 * l * along,
                                      .color = palette::kForce,
                                      .widthPx = t.px(1.2),
                                      .headLengthPx = t.px(5.5),
                                      .headWidthPx = t.px(4.5)});
    }
    if (f->actsOnDeformation())
      appendFieldLines(*f, centre, side, palette::kForce, t.px(0.5), marks);
    out.labels.push_back(
        {.text = std::string(f->strength.symbol) + " = " + formatNumber(strength, 6),
         .position = {x + 0.5 * t.px(kKeyWidth), top + side + t.px(kKeyLabelDrop)},
         .sizePx = t.px(7),
         .color = palette::kText,
         .anchor = Anchor::kCenter});
    top += side + t.px(kKeyLabelDrop + kKeyRowGap);
  }
}

// Arrowheads along the path at even arc-length intervals, tangent to it and
// pointing the way the particle goes: an arrow of twice its head's length,
// centred on the path, whose head takes its front half.
void describeDirection(const TraceFigure& t, const TraceChoices& c, double pixelsPerUnit,
                       const Typesetting& type, View& view) {
  if (c.arrows <= 0) return;
  // 4.5 pt, or a third of the arrows' spacing where the plot is small: a
  // panel of a multi-panel figure keeps its arrows apart.
  const double spacingPx = c.pathLength / c.arrows * pixelsPerUnit;
  const double head = std::min(type.px(4.5), spacingPx / 3), half = head / pixelsPerUnit;
  double along = 0;  // arc length at the start of segment i
  std::size_t i = 0;
  for (int j = 0; j < c.arrows; ++j) {
    const double at = (j + 0.5) * c.pathLength / c.arrows;
    Vec2 a, b;
    for (;; ++i) {
      a = positionOf(t.samples[i]);
      b = positionOf(t.samples[i + 1]);
      const double length = (b - a).norm();
      if (along + length >= at || i + 2 >= t.samples.size()) break;
      along += length;
    }
    const double length = (b - a).norm();
    if (length <= 0) continue;
    const Vec2 d = (b - a) / length;
    const Vec2 q = a + std::clamp(at - along, 0.0, length) * d;
    view.shapes.emplace_back(
        Arrow{.from = q - half * d,
              .to = q + half * d,
              .color = palette::kVelocity,
              .widthPx = std::max(type.px(0.5), std::min(type.px(0.75), 0.2 * head)),
              .headLengthPx = head,
              .headWidthPx = 0.8 * head});
  }
}

}  // namespace

TraceChoices traceChoices(const TraceFigure& t) {
  TraceChoices c;
  if (t.samples.empty()) return c;
  Vec2 lo = positionOf(t.samples.front()), hi = lo;
  double stretch = 1;
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const simulation::Sample& s = t.samples[i];
    lo = lo.cwiseMin(positionOf(s));
    hi = hi.cwiseMax(positionOf(s));
    if (i > 0) c.pathLength += (positionOf(s) - positionOf(t.samples[i - 1])).norm();
    stretch = std::max(stretch, snapshotShape(s, 1.0, t.deformationScale).semiMajor);
  }
  const double extent = (hi - lo).maxCoeff();
  // A particle at rest (a path within a thousandth of a unit, as a
  // motionless state decays): the plot is its body, a unit across.
  if (!(extent > kRestExtent)) {
    c.bodyRadius = 0.5;
    c.snapshots = 1;
    return c;
  }
  c.bodyRadius = kBodyShare * extent;
  const double reach = kAxisReach * c.bodyRadius * stretch;
  const double fit = std::floor(c.pathLength / (kSnapshotGap * reach)) + 1;
  c.snapshots = static_cast<int>(std::clamp(fit, double{kMinSnapshots}, double{kMaxSnapshots}));
  const double interval = c.pathLength / (c.snapshots - 1);
  int k = static_cast<int>(std::ceil(interval / (kArrowSpacingShare * extent)));
  if (k % 2 == 0) ++k;
  c.arrows = (c.snapshots - 1) * std::max(1, k);
  return c;
}

namespace {

// Axes over the plot's world: about a tick every 55 pt across, 45 pt up.
std::pair<AxisSpec, AxisSpec> traceAxes(const Camera& camera, const Typesetting& t) {
  const auto [lo, hi] = camera.visibleWorld();
  return {lengthAxis(lo.x(), hi.x(), std::max(2.0, camera.viewport.width / t.px(55)), "x"),
          lengthAxis(lo.y(), hi.y(), std::max(2.0, camera.viewport.height / t.px(45)), "y")};
}

// The parameter line and the window, in rows no wider than `width`, broken
// between its groups ("γ = 3    κ = 0.2    t from 500 to 525"), never
// within one; none where the figure has no parameter line.
std::vector<std::string> parameterRows(const TraceFigure& trace, double width, const AxesLayout& l,
                                       const Typesetting& t) {
  if (!trace.parameterLine) return {};
  std::vector<std::string> groups;
  const std::string line = parameterLine(trace.caption);
  const std::string gap = "    ";
  for (std::size_t at = 0; at <= line.size();) {
    const std::size_t next = line.find(gap, at);
    groups.push_back(line.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) break;
    at = next + gap.size();
  }
  if (!trace.samples.empty()) {
    groups.push_back("t from " + formatNumber(trace.samples.front().t, 6) + " to " +
                     formatNumber(trace.samples.back().t, 6));
  }
  std::vector<std::string> rows;
  for (const std::string& g : groups) {
    if (g.empty()) continue;
    if (!rows.empty() && t.textWidth(rows.back() + gap + g, l.legendSize) <= width) {
      rows.back() += gap + g;
    } else {
      rows.push_back(g);
    }
  }
  return rows;
}

// The room under the axes: the parameter rows, where there are any.
double rowsBelow(const TraceFigure& trace, double width, const AxesLayout& l,
                 const Typesetting& t) {
  return roomForRows(static_cast<int>(parameterRows(trace, width, l, t).size()), l, t);
}

// Margins for the axes a figure of this box would have: measured on ticks
// over the box itself.
Margins boxMargins(const TraceBox& box, int title, const AxesLayout& l, const Typesetting& t) {
  const AxisSpec x = lengthAxis(box.lo.x(), box.hi.x(), 4, "x");
  const AxisSpec y = lengthAxis(box.lo.y(), box.hi.y(), 4, "y");
  return axesMargins(x, y, title, l, t);
}

}  // namespace

std::pair<int, int> traceFigureSize(const TraceFigure& t, std::optional<int> width,
                                    std::optional<int> height, const Typesetting& type) {
  if (width && height) return {*width, *height};
  const AxesLayout l = traceLayout(hasForces(t));
  const Plan p = plan(t);
  const double guessWidth = width ? *width : type.px(kMinFigureWidth);
  const int title = titleLines(t.title, {0, 0, guessWidth, 0}, l, type);
  const Margins m = boxMargins(p.box, title, l, type);
  const double marginW = m.left + m.right,
               marginH = m.top + m.bottom + rowsBelow(t, guessWidth - m.left, l, type);
  const Vec2 size = p.box.size();
  const double aspect = size.x() / size.y();  // the plot's width over its height
  auto shorter = [](double longer, double ratio) {
    return longer * std::clamp(ratio, kMinPlotShare, 1.0);
  };
  double w = 0, h = 0;
  if (width) {
    w = *width;
    const double plotW = std::max(1.0, w - marginW);
    // A tall path (a fall) no taller than a column holds: the plot narrower.
    h = std::min(marginH + std::clamp(plotW / aspect, kMinPlotShare * plotW, plotW / kMinPlotShare),
                 kMaxHeightOverWidth * w);
  } else if (height) {
    h = *height;
    const double plotH = std::max(1.0, h - marginH);
    w = marginW + std::clamp(plotH * aspect, kMinPlotShare * plotH, plotH / kMinPlotShare);
  } else {
    const double longer = type.px(kPlotLongSide);
    const double plotW = aspect >= 1 ? longer : shorter(longer, aspect);
    const double plotH = aspect >= 1 ? shorter(longer, 1 / aspect) : longer;
    w = std::max(marginW + plotW, type.px(kMinFigureWidth));
    h = marginH + plotH;
  }
  auto side = [](double x) { return static_cast<int>(std::clamp(std::round(x), 16.0, 16384.0)); };
  return {side(w), side(h)};
}

void describeTraceFigure(const TraceFigure& t, const PixelRect& rect, const Typesetting& type,
                         Frame& out) {
  const bool forces = hasForces(t);
  const AxesLayout layout = traceLayout(forces);
  const Plan p = plan(t);
  const int title = titleLines(t.title, rect, layout, type);

  // One unit of length the same on both axes; the box centred, the plot's
  // spare room on one axis showing more of the plane. The margins are the
  // ticks' labels measured, and the ticks follow the plot: a second pass
  // with the margins of the first's ticks.
  View view;
  PixelRect plot;
  AxisSpec x, y;
  Margins margins = boxMargins(p.box, title, layout, type);
  for (int pass = 0; pass < 3; ++pass) {
    plot = tracePlot(rect, margins,
                     rowsBelow(t, rect.width - margins.left - type.px(layout.edge), layout, type));
    view.camera.viewport = plot;
    view.camera.center = p.box.centre();
    view.camera.pixelsPerUnit =
        std::min(plot.width / p.box.size().x(), plot.height / p.box.size().y());
    view.camera.yScale = 1;
    std::tie(x, y) = traceAxes(view.camera, type);
    const Margins next = axesMargins(x, y, title, layout, type);
    if (std::abs(next.left - margins.left) < 0.5 && std::abs(next.right - margins.right) < 0.5)
      break;
    margins = next;
  }

  if (t.samples.size() > 1) {
    std::vector<Vec2> path;
    path.reserve(t.samples.size());
    for (const simulation::Sample& s : t.samples) path.push_back(positionOf(s));
    view.shapes.emplace_back(solidLine(std::move(path), palette::kTrail, type.px(0.75)));
  }
  for (const std::size_t i : p.snapshots) {
    const simulation::Sample& s = t.samples[i];
    const BodyShape body = snapshotShape(s, p.choices.bodyRadius, t.deformationScale);
    appendBody(positionOf(s), body, type.px(0.6), view);
  }
  describeDirection(t, p.choices, view.camera.pixelsPerUnit, type, view);
  out.views.push_back(std::move(view));

  // The frame over the path, in a view that does not clip its outer half.
  View marks = pixelView(rect);
  marks.shapes.emplace_back(plotFrame(toWorld({plot.x, plot.y + plot.height}),
                                      toWorld({plot.x + plot.width, plot.y}), layout, type));
  describeAxes(plot, x, y, layout, type, marks, out);
  if (forces) describeForces(t.caption.parameters, plot, type, marks, out);
  out.views.push_back(std::move(marks));

  // The title over the whole figure's width, not only the plot's: a narrow
  // plot (a straight fall) keeps its title whole.
  describeTitle(t.title, plot, rect, layout, type, out);
  const double left = rect.x + margins.left, right = rect.x + rect.width - type.px(layout.edge);
  double baseline = firstRowUnder(plot, x, layout, type);
  for (const std::string& row : parameterRows(t, right - left, layout, type)) {
    Label parameters{.text = row,
                     .position = {left, baseline},
                     .sizePx = type.px(layout.legendSize),
                     .color = palette::kSubtleText,
                     .anchor = Anchor::kLeft};
    parameters.maxWidthPx = right - left;
    out.labels.push_back(std::move(parameters));
    baseline += type.px(layout.legendRowHeight);
  }
}

}  // namespace spp::frame
