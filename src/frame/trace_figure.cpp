#include "frame/trace_figure.h"

#include <algorithm>
#include <cmath>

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

// The plot's sizes at scale 1 (frame/figure_axes.h): the usual margins, and
// a column to the right of the plot for the forces.
constexpr double kKeyGap = 26, kKeyWidth = 92, kKeyCell = 76, kKeyLabelDrop = 22, kKeyRowGap = 18;
// The automatic size: the plot's longer side, its shorter side at least this
// share of it, and the figure at least this wide for its title and captions.
constexpr double kPlotLongSide = 900, kMinPlotShare = 0.35, kMinFigureWidth = 760;

AxesLayout traceLayout(bool forces) {
  AxesLayout l;
  l.left = 82;
  l.right = 24 + (forces ? kKeyGap + kKeyWidth : 0);
  l.top = 40;
  l.bottom = 78;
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

// The plot's place: the figure's rect after the margins, the parameter line under it.
// Whole pixels, so that the frame's edges fall on the same pixels as the
// viewport's.
PixelRect tracePlot(const PixelRect& rect, const AxesLayout& l, double u) {
  const PixelRect r = plotArea(rect, l, u, l.legendRowHeight * u);
  const double x = std::ceil(r.x), y = std::ceil(r.y);
  return {x, y, std::max(1.0, std::floor(r.x + r.width) - x),
          std::max(1.0, std::floor(r.y + r.height) - y)};
}

// The forces, each once, in a column right of the plot: an arrow along a
// force on v, double-headed lines along the axis of a tensor on S (it does
// not change with the sign of E), each with its strength under it.
void describeForces(const model::Parameters& p, const PixelRect& plot, double u, View& marks,
                    Frame& out) {
  const std::vector<const model::ForceField*> forces = model::activeForces(p);
  const double side = kKeyCell * u, x = plot.x + plot.width + kKeyGap * u;
  double top = plot.y;
  for (const model::ForceField* f : forces) {
    const double strength = f->strengthIn(p);
    const Vec2 centre = toWorld({x + 0.5 * kKeyWidth * u, top + 0.5 * side});
    if (f->actsOnVelocity()) {
      const Vec2 along = forceDirection(*f, strength);
      const double l = 0.8 * side;
      marks.shapes.emplace_back(Arrow{.from = centre - 0.5 * l * along,
                                      .to = centre + 0.5 * l * along,
                                      .color = palette::kForce,
                                      .widthPx = 3.0 * u,
                                      .headLengthPx = 14.0 * u,
                                      .headWidthPx = 11.0 * u});
    }
    if (f->actsOnDeformation()) appendFieldLines(*f, centre, side, palette::kForce, u, marks);
    out.labels.push_back(
        {.text = std::string(f->strength.symbol) + " = " + formatNumber(strength, 6),
         .position = {x + 0.5 * kKeyWidth * u, top + side + kKeyLabelDrop * u},
         .sizePx = 15.0 * u,
         .color = palette::kText,
         .anchor = Anchor::kCenter});
    top += side + (kKeyLabelDrop + kKeyRowGap) * u;
  }
}

// Arrowheads along the path at even arc-length intervals, tangent to it and
// pointing the way the particle goes: an arrow of twice its head's length,
// centred on the path, whose head takes its front half.
void describeDirection(const TraceFigure& t, const TraceChoices& c, double pixelsPerUnit, double u,
                       View& view) {
  if (c.arrows <= 0) return;
  const double head = 11.0 * u, half = head / pixelsPerUnit;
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
    view.shapes.emplace_back(Arrow{.from = q - half * d,
                                   .to = q + half * d,
                                   .color = palette::kVelocity,
                                   .widthPx = 1.6 * u,
                                   .headLengthPx = head,
                                   .headWidthPx = 9.0 * u});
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

std::pair<int, int> traceFigureSize(const TraceFigure& t, std::optional<int> width,
                                    std::optional<int> height, double u) {
  if (width && height) return {*width, *height};
  const AxesLayout l = traceLayout(hasForces(t));
  const double marginW = (l.left + l.right) * u,
               marginH = (l.top + l.bottom + l.legendRowHeight) * u;
  const Vec2 size = plan(t).box.size();
  const double aspect = size.x() / size.y();  // the plot's width over its height
  auto shorter = [](double longer, double ratio) {
    return longer * std::clamp(ratio, kMinPlotShare, 1.0);
  };
  double w = 0, h = 0;
  if (width) {
    w = *width;
    const double plotW = std::max(1.0, w - marginW);
    h = marginH + std::clamp(plotW / aspect, kMinPlotShare * plotW, plotW / kMinPlotShare);
  } else if (height) {
    h = *height;
    const double plotH = std::max(1.0, h - marginH);
    w = marginW + std::clamp(plotH * aspect, kMinPlotShare * plotH, plotH / kMinPlotShare);
  } else {
    const double longer = kPlotLongSide * u;
    const double plotW = aspect >= 1 ? longer : shorter(longer, aspect);
    const double plotH = aspect >= 1 ? shorter(longer, 1 / aspect) : longer;
    w = std::max(marginW + plotW, kMinFigureWidth * u);
    h = marginH + plotH;
  }
  auto side = [](double x) { return static_cast<int>(std::clamp(std::round(x), 16.0, 16384.0)); };
  return {side(w), side(h)};
}

void describeTraceFigure(const TraceFigure& t, const PixelRect& rect, double u, Frame& out) {
  const bool forces = hasForces(t);
  AxesLayout layout = traceLayout(forces);
  const Plan p = plan(t);

  // One unit of length the same on both axes; the box centred, the plot's
  // spare room on one axis showing more of the plane. The left margin
  // widens where the y tick labels need it (a second pass with it).
  View view;
  PixelRect plot;
  AxisSpec x, y;
  for (int pass = 0; pass < 2; ++pass) {
    plot = tracePlot(rect, layout, u);
    view.camera.viewport = plot;
    view.camera.center = p.box.centre();
    view.camera.pixelsPerUnit =
        std::min(plot.width / p.box.size().x(), plot.height / p.box.size().y());
    view.camera.yScale = 1;
    const auto [lo, hi] = view.camera.visibleWorld();
    x = lengthAxis(lo.x(), hi.x(), std::max(2.0, plot.width / 110), "x");
    y = lengthAxis(lo.y(), hi.y(), std::max(2.0, plot.height / 90), "y");
    // The y label clear of the widest tick label, and the figure's edge
    // clear of the y label.
    double widest = 0;
    for (const Tick& tick : y.ticks)
      widest = std::max(widest, estimatedTextWidth(tick.label, layout.tickLabelSize * u) / u);
    layout.yLabelShift =
        std::max(layout.yLabelShift, layout.tickLabelGap + widest + 0.6 * layout.axisLabelSize);
    const double left = layout.tickLength + layout.yLabelShift + 0.6 * layout.axisLabelSize + 8;
    if (left <= layout.left) break;
    layout.left = left;
  }

  if (t.samples.size() > 1) {
    std::vector<Vec2> path;
    path.reserve(t.samples.size());
    for (const simulation::Sample& s : t.samples) path.push_back(positionOf(s));
    view.shapes.emplace_back(solidLine(std::move(path), palette::kTrail, 1.5 * u));
  }
  for (const std::size_t i : p.snapshots) {
    const simulation::Sample& s = t.samples[i];
    const BodyShape body = snapshotShape(s, p.choices.bodyRadius, t.deformationScale);
    appendBody(positionOf(s), body, 1.3 * u, view);
  }
  describeDirection(t, p.choices, view.camera.pixelsPerUnit, u, view);
  out.views.push_back(std::move(view));

  // The frame over the path, in a view that does not clip its outer half.
  View marks = pixelView(rect);
  marks.shapes.emplace_back(plotFrame(toWorld({plot.x, plot.y + plot.height}),
                                      toWorld({plot.x + plot.width, plot.y}), layout, u));
  describeAxes(plot, x, y, layout, u, marks, out);
  if (forces) describeForces(t.caption.parameters, plot, u, marks, out);
  out.views.push_back(std::move(marks));

  // The title over the whole figure's width, not only the plot's: a narrow
  // plot (a straight fall) keeps its title whole.
  const double right = rect.x + rect.width - 24 * u;
  Label title{.text = t.title,
              .position = {plot.x, plot.y - layout.titleRise * u},
              .sizePx = layout.titleSize * u,
              .color = palette::kText,
              .anchor = Anchor::kLeft};
  title.maxWidthPx = right - plot.x;
  out.labels.push_back(std::move(title));
  std::string line = parameterLine(t.caption);
  if (!t.samples.empty()) {
    line += "    t from " + formatNumber(t.samples.front().t, 6) + " to " +
            formatNumber(t.samples.back().t, 6);
  }
  Label parameters{
      .text = line,
      .position = {plot.x, plot.y + plot.height + (layout.tickLength + layout.xLabelDrop) * u +
                               layout.legendRowHeight * u},
      .sizePx = layout.legendSize * u,
      .color = palette::kSubtleText,
      .anchor = Anchor::kLeft};
  parameters.maxWidthPx = right - plot.x;
  out.labels.push_back(std::move(parameters));
}

}  // namespace spp::frame
