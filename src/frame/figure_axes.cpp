#include "frame/figure_axes.h"

#include <algorithm>
#include <cmath>

#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"

namespace spp::frame {
namespace {

double across(double value, const AxisSpec& axis, double length) {
  return (value - axis.from) / (axis.to - axis.from) * length;
}

}  // namespace

std::vector<Tick> niceTicks(double from, double to, double targetCount, int digits) {
  const double step = niceStep(to - from, targetCount);
  std::vector<Tick> ticks;
  // Values at whole multiples of the step; -0 is printed as 0.
  for (double v = std::ceil(from / step - 1e-9) * step; v <= to + 1e-9 * step; v += step) {
    ticks.push_back({v, formatNumber(std::abs(v) < 1e-12 ? 0.0 : v, digits)});
  }
  return ticks;
}

PixelRect plotArea(const PixelRect& rect, const AxesLayout& l, double u, double extraBottom) {
  const double left = l.left * u, right = l.right * u, top = l.top * u;
  const double bottom = l.bottom * u + extraBottom;
  return {rect.x + left, rect.y + top, rect.width - left - right, rect.height - top - bottom};
}

PixelRect equalScalePlot(const PixelRect& rect, const AxesLayout& l, double u, double extraBottom,
                         double dataWidth, double dataHeight, double& pixelsPerUnit) {
  const PixelRect space = plotArea(rect, l, u, extraBottom);
  pixelsPerUnit = std::min(space.width / dataWidth, space.height / dataHeight);
  const double w = pixelsPerUnit * dataWidth, h = pixelsPerUnit * dataHeight;
  return {space.x + 0.5 * (space.width - w), space.y + 0.5 * (space.height - h), w, h};
}

Polyline plotFrame(const Vec2& lo, const Vec2& hi, const AxesLayout& l, double u) {
  return solidLine({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo}, palette::kText,
                   l.lineWidth * u);
}

void describeAxes(const PixelRect& plot, const AxisSpec& x, const AxisSpec& y, const AxesLayout& l,
                  double u, View& marks, Frame& out) {
  const double tick = l.tickLength * u;
  for (const Tick& t : x.ticks) {
    const Vec2 at(plot.x + across(t.at, x, plot.width), plot.y + plot.height);
    marks.shapes.emplace_back(
        solidLine({toWorld(at), toWorld(at + Vec2(0, tick))}, palette::kText, l.lineWidth * u));
    out.labels.push_back({t.label, at + Vec2(0, tick + l.tickLabelDrop * u), l.tickLabelSize * u,
                          palette::kText, Anchor::kCenter});
  }
  for (const Tick& t : y.ticks) {
    const Vec2 at(plot.x, plot.y + plot.height - across(t.at, y, plot.height));
    marks.shapes.emplace_back(
        solidLine({toWorld(at), toWorld(at - Vec2(tick, 0))}, palette::kText, l.lineWidth * u));
    out.labels.push_back({t.label, at + Vec2(-tick - l.tickLabelGap * u, 6 * u),
                          l.tickLabelSize * u, palette::kText, Anchor::kRight});
  }
  out.labels.push_back({x.label,
                        {plot.x + 0.5 * plot.width, plot.y + plot.height + tick + l.xLabelDrop * u},
                        l.axisLabelSize * u,
                        palette::kText,
                        Anchor::kCenter});
  out.labels.push_back({y.label,
                        {plot.x - tick - l.yLabelShift * u, plot.y + 0.5 * plot.height + 8 * u},
                        l.axisLabelSize * u,
                        palette::kText,
                        Anchor::kCenter});
}

void describeTitle(const std::string& title, const PixelRect& plot, const AxesLayout& l, double u,
                   Frame& out) {
  out.labels.push_back(
      {title, {plot.x, plot.y - l.titleRise * u}, l.titleSize * u, palette::kText, Anchor::kLeft});
}

void describeLegendRows(const std::vector<LegendEntry>& entries, const LegendRows& rows, double u,
                        View& marks, Frame& out) {
  double x = rows.origin.x(), y = rows.origin.y();
  for (const LegendEntry& e : entries) {
    double advance = rows.markerAdvance;
    if (e.marker) {
      Marker m = *e.marker;
      m.center = toWorld({x + 8 * u, y - 5 * u});
      marks.shapes.emplace_back(m);
      out.labels.push_back(
          {e.text, {x + 22 * u, y}, rows.textSize * u, e.textColor, Anchor::kLeft});
    } else if (e.line) {
      Polyline line = *e.line;
      line.points = {toWorld({x, y - 5 * u}), toWorld({x + 22 * u, y - 5 * u})};
      marks.shapes.emplace_back(std::move(line));
      out.labels.push_back(
          {e.text, {x + 30 * u, y}, rows.textSize * u, e.textColor, Anchor::kLeft});
      advance = rows.lineAdvance;
    } else {
      out.labels.push_back({e.text, {x, y}, rows.textSize * u, e.textColor, Anchor::kLeft});
    }
    x += advance * u;
    if (x > rows.wrapAt) {
      x = rows.origin.x();
      y += rows.rowHeight * u;
    }
  }
}

void describeLegendColumn(const std::vector<LegendEntry>& entries, const Vec2& origin,
                          double lineHeight, double textSize, double u, Frame& out) {
  double y = origin.y();
  for (const LegendEntry& e : entries) {
    out.labels.push_back({e.text, {origin.x(), y}, textSize * u, e.textColor, Anchor::kRight});
    y += lineHeight * u;
  }
}

}  // namespace spp::frame
