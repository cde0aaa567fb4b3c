#include "frame/figure_axes.h"

#include <algorithm>
#include <cmath>

#include "frame/grid.h"
#include "frame/math_text.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"

namespace spp::frame {
namespace {

double across(double value, const AxisSpec& axis, double length) {
  return (value - axis.from) / (axis.to - axis.from) * length;
}

// The space before an entry's text: its symbol, and a gap after it.
double symbolWidth(const LegendEntry& e, double u) {
  if (e.line) return 30 * u;
  if (e.marker || e.box) return 22 * u;
  return 0;
}

// An entry's whole width in a row: symbol, text, and the gap to the next.
double entryWidth(const LegendEntry& e, const AxesLayout& l, double u) {
  return symbolWidth(e, u) + estimatedTextWidth(e.text, l.legendSize * u) + 28 * u;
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
  return {rect.x + left, rect.y + top, std::max(1.0, rect.width - left - right),
          std::max(1.0, rect.height - top - bottom)};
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
    out.labels.push_back({.text = t.label,
                          .position = at + Vec2(0, tick + l.tickLabelDrop * u),
                          .sizePx = l.tickLabelSize * u,
                          .color = palette::kText,
                          .anchor = Anchor::kCenter});
  }
  for (const Tick& t : y.ticks) {
    const Vec2 at(plot.x, plot.y + plot.height - across(t.at, y, plot.height));
    marks.shapes.emplace_back(
        solidLine({toWorld(at), toWorld(at - Vec2(tick, 0))}, palette::kText, l.lineWidth * u));
    // The baseline a third of the size below the tick: the digits' middle on it.
    out.labels.push_back(
        {.text = t.label,
         .position = at + Vec2(-tick - l.tickLabelGap * u, 0.36 * l.tickLabelSize * u),
         .sizePx = l.tickLabelSize * u,
         .color = palette::kText,
         .anchor = Anchor::kRight});
  }
  out.labels.push_back(
      {.text = x.label,
       .position = {plot.x + 0.5 * plot.width, plot.y + plot.height + tick + l.xLabelDrop * u},
       .sizePx = l.axisLabelSize * u,
       .color = palette::kText,
       .anchor = Anchor::kCenter});
  out.labels.push_back({.text = y.label,
                        .position = {plot.x - tick - l.yLabelShift * u,
                                     plot.y + 0.5 * plot.height + 0.36 * l.axisLabelSize * u},
                        .sizePx = l.axisLabelSize * u,
                        .color = palette::kText,
                        .anchor = Anchor::kCenter});
}

void describeTitle(const std::string& title, const PixelRect& plot, const AxesLayout& l, double u,
                   Frame& out) {
  Label label{.text = title,
              .position = {plot.x, plot.y - l.titleRise * u},
              .sizePx = l.titleSize * u,
              .color = palette::kText,
              .anchor = Anchor::kLeft};
  label.maxWidthPx = plot.width;
  out.labels.push_back(std::move(label));
}

double estimatedTextWidth(const std::string& text, double sizePx) {
  // Characters, not bytes; sub- and superscripts are smaller.
  double width = 0;
  for (const TextRun& r : parseMathText(text)) {
    std::size_t characters = 0;
    for (const char c : r.text) characters += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    width += static_cast<double>(characters) * (r.script == Script::kNormal ? 1.0 : kScriptSize);
  }
  return 0.56 * sizePx * width;
}

int legendRows(const std::vector<LegendEntry>& entries, double width, const AxesLayout& l,
               double u) {
  if (entries.empty()) return 0;
  int rows = 1;
  double x = 0;
  for (const LegendEntry& e : entries) {
    const double w = entryWidth(e, l, u);
    if (x > 0 && x + w > width) {
      ++rows;
      x = 0;
    }
    x += w;
  }
  return rows;
}

int describeLegendRows(const std::vector<LegendEntry>& entries, const Vec2& origin, double wrapAt,
                       const AxesLayout& l, double u, View& marks, Frame& out) {
  if (entries.empty()) return 0;
  double x = origin.x(), y = origin.y();
  int rows = 1;
  const double size = l.legendSize * u;
  for (const LegendEntry& e : entries) {
    const double w = entryWidth(e, l, u);
    if (x > origin.x() && x + w > wrapAt) {
      x = origin.x();
      y += l.legendRowHeight * u;
      ++rows;
    }
    // The symbol's centre at the middle of the text's x-height.
    const double middle = y - 0.33 * size;
    if (e.marker) {
      Marker m = *e.marker;
      m.center = toWorld({x + 8 * u, middle});
      marks.shapes.emplace_back(m);
    } else if (e.line) {
      Polyline line = *e.line;
      line.points = {toWorld({x, middle}), toWorld({x + 22 * u, middle})};
      marks.shapes.emplace_back(std::move(line));
    } else if (e.box) {
      marks.shapes.emplace_back(
          Box{toWorld({x, middle + 6 * u}), toWorld({x + 16 * u, middle - 6 * u}), *e.box});
    }
    out.labels.push_back({.text = e.text,
                          .position = {x + symbolWidth(e, u), y},
                          .sizePx = size,
                          .color = e.textColor,
                          .anchor = Anchor::kLeft});
    x += w;
  }
  return rows;
}

}  // namespace spp::frame
