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

// DejaVu Sans: capitals and digits 0.73 em tall, descenders (g, ψ, φ) 0.24
// em below the baseline; a little over both, so that nothing set touches.
constexpr double kAscent = 0.76, kDescent = 0.24;

// A y tick label's baseline this much of its size below the tick: the
// digits' middle on it.
constexpr double kMiddleDrop = 0.36;

// A title's lines this many times its size apart.
constexpr double kTitleLeading = 1.25;

// Legend sizes, points: a line's sample, a marker's or box's room, the gap
// after the symbol and the gap after the entry.
constexpr double kLineSample = 14, kMarkerSample = 7, kSymbolGap = 3, kEntryGap = 9;

double across(double value, const AxisSpec& axis, double length) {
  return (value - axis.from) / (axis.to - axis.from) * length;
}

double symbolWidth(const LegendEntry& e, const Typesetting& t) {
  if (e.line) return t.px(kLineSample + kSymbolGap);
  if (e.marker || e.box) return t.px(kMarkerSample + kSymbolGap);
  return 0;
}

// An entry's whole width in a row: symbol, text, and the gap to the next.
double entryWidth(const LegendEntry& e, const AxesLayout& l, const Typesetting& t) {
  return symbolWidth(e, t) + t.textWidth(e.text, l.legendSize) + t.px(kEntryGap);
}

double widestLabel(const std::vector<Tick>& ticks, double sizePt, const Typesetting& t) {
  double widest = 0;
  for (const Tick& tick : ticks) widest = std::max(widest, t.textWidth(tick.label, sizePt));
  return widest;
}

double textHeight(const std::string& text, double sizePx) {
  return textAscent(text, sizePx) + textDescent(text, sizePx);
}

// The x tick labels' tallest ascent and deepest descent.
std::pair<double, double> tickLabelExtent(const AxisSpec& x, double sizePx) {
  double up = kAscent * sizePx, down = kDescent * sizePx;
  for (const Tick& t : x.ticks) {
    up = std::max(up, textAscent(t.label, sizePx));
    down = std::max(down, textDescent(t.label, sizePx));
  }
  return {up, down};
}

// From the plot's bottom edge to the x axis label's baseline.
double xLabelDrop(const AxisSpec& x, const AxesLayout& l, const Typesetting& t) {
  if (!x.labelled) return t.px(l.tickLength);
  const auto [up, down] = tickLabelExtent(x, t.px(l.tickLabelSize));
  return t.px(l.tickLength + l.tickGap) + up + down + t.px(l.labelGap) +
         textAscent(x.label, t.px(l.axisLabelSize));
}

}  // namespace

double textAscent(const std::string& text, double sizePx) {
  double up = kAscent * sizePx;
  for (const TextRun& r : parseMathText(text)) {
    if (r.script == Script::kSuperscript)
      up = std::max(up, (kSuperscriptRise + kScriptSize * kAscent) * sizePx);
  }
  return up;
}

double textDescent(const std::string& text, double sizePx) {
  double down = kDescent * sizePx;
  for (const TextRun& r : parseMathText(text)) {
    if (r.script == Script::kSubscript)
      down = std::max(down, (kSubscriptDrop + kScriptSize * kDescent) * sizePx);
  }
  return down;
}

std::vector<Tick> niceTicks(double from, double to, double targetCount, int digits) {
  const double step = niceStep(to - from, targetCount);
  std::vector<Tick> ticks;
  // Values at whole multiples of the step; -0 is printed as 0.
  for (double v = std::ceil(from / step - 1e-9) * step; v <= to + 1e-9 * step; v += step) {
    ticks.push_back({v, formatNumber(std::abs(v) < 1e-12 ? 0.0 : v, digits)});
  }
  return ticks;
}

Margins axesMargins(const AxisSpec& x, const AxisSpec& y, int titleLines, const AxesLayout& l,
                    const Typesetting& t) {
  const double tickSize = t.px(l.tickLabelSize), labelSize = t.px(l.axisLabelSize);
  Margins m;
  // Left: the y label, a gap, the widest y tick label, the tick; the first x
  // tick label's half, where it stands on the plot's corner.
  const double yLabel = y.labelled ? t.textWidth(y.label, l.axisLabelSize) : 0;
  m.left = t.px(l.edge + l.tickLength);
  if (y.labelled) {
    m.left += yLabel + (yLabel > 0 ? t.px(l.labelGap) : 0) +
              widestLabel(y.ticks, l.tickLabelSize, t) + t.px(l.tickGap);
  }
  if (x.labelled && !x.ticks.empty() &&
      std::abs(x.ticks.front().at - x.from) < 1e-9 * std::abs(x.to - x.from))
    m.left =
        std::max(m.left, 0.5 * t.textWidth(x.ticks.front().label, l.tickLabelSize) + t.px(l.edge));
  m.left = std::max(m.left, t.px(l.markerRoom + l.edge));
  // Right: the last x tick label's half where it stands on the corner, and
  // the markers on the edge.
  m.right = t.px(l.markerRoom + l.edge);
  if (x.labelled && !x.ticks.empty() &&
      std::abs(x.ticks.back().at - x.to) < 1e-6 * std::abs(x.to - x.from)) {
    m.right =
        std::max(m.right, 0.5 * t.textWidth(x.ticks.back().label, l.tickLabelSize) + t.px(l.edge));
  }
  m.right += t.px(l.rightReserve);
  // Top: half the top y tick label, the markers, the title above them.
  m.top = t.px(l.edge) + std::max(0.5 * textHeight("0", tickSize), t.px(l.markerRoom));
  if (titleLines > 0) {
    m.top += textHeight("(a)", t.px(l.titleSize)) +
             (titleLines - 1) * t.px(kTitleLeading * l.titleSize) + t.px(l.titleGap);
  }
  // Bottom: the x tick labels, the x label.
  m.bottom = xLabelDrop(x, l, t) + (x.labelled ? textDescent(x.label, labelSize) : 0) +
             t.px(l.edge + l.markerRoom);
  return m;
}

PixelRect plotArea(const PixelRect& rect, const Margins& m, double extraBottom) {
  return {rect.x + m.left, rect.y + m.top, std::max(1.0, rect.width - m.left - m.right),
          std::max(1.0, rect.height - m.top - m.bottom - extraBottom)};
}

PixelRect equalScalePlot(const PixelRect& rect, const Margins& m, double extraBottom,
                         double dataWidth, double dataHeight, double& pixelsPerUnit) {
  const PixelRect space = plotArea(rect, m, extraBottom);
  pixelsPerUnit = std::min(space.width / dataWidth, space.height / dataHeight);
  const double w = pixelsPerUnit * dataWidth, h = pixelsPerUnit * dataHeight;
  return {space.x + 0.5 * (space.width - w), space.y + 0.5 * (space.height - h), w, h};
}

Polyline plotFrame(const Vec2& lo, const Vec2& hi, const AxesLayout& l, const Typesetting& t) {
  return solidLine({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo}, palette::kText,
                   t.px(l.lineWidth));
}

void describeAxes(const PixelRect& plot, const AxisSpec& x, const AxisSpec& y, const AxesLayout& l,
                  const Typesetting& t, View& marks, Frame& out) {
  const double tick = t.px(l.tickLength), line = t.px(l.lineWidth);
  const double tickSize = t.px(l.tickLabelSize), labelSize = t.px(l.axisLabelSize);
  const double xTickBaseline = tick + t.px(l.tickGap) + tickLabelExtent(x, tickSize).first;
  for (const Tick& k : x.ticks) {
    const Vec2 at(plot.x + across(k.at, x, plot.width), plot.y + plot.height);
    marks.shapes.emplace_back(
        solidLine({toWorld(at), toWorld(at + Vec2(0, tick))}, palette::kText, line));
    if (!x.labelled) continue;
    out.labels.push_back({.text = k.label,
                          .position = at + Vec2(0, xTickBaseline),
                          .sizePx = tickSize,
                          .color = palette::kText,
                          .anchor = Anchor::kCenter});
  }
  for (const Tick& k : y.ticks) {
    const Vec2 at(plot.x, plot.y + plot.height - across(k.at, y, plot.height));
    marks.shapes.emplace_back(
        solidLine({toWorld(at), toWorld(at - Vec2(tick, 0))}, palette::kText, line));
    if (!y.labelled) continue;
    out.labels.push_back({.text = k.label,
                          .position = at + Vec2(-tick - t.px(l.tickGap), kMiddleDrop * tickSize),
                          .sizePx = tickSize,
                          .color = palette::kText,
                          .anchor = Anchor::kRight});
  }
  if (x.labelled) {
    out.labels.push_back(
        {.text = x.label,
         .position = {plot.x + 0.5 * plot.width, plot.y + plot.height + xLabelDrop(x, l, t)},
         .sizePx = labelSize,
         .color = palette::kText,
         .anchor = Anchor::kCenter});
  }
  if (!y.labelled) return;
  const double yTicks = widestLabel(y.ticks, l.tickLabelSize, t);
  out.labels.push_back({.text = y.label,
                        .position = {plot.x - tick - t.px(l.tickGap) - yTicks - t.px(l.labelGap),
                                     plot.y + 0.5 * plot.height + kMiddleDrop * labelSize},
                        .sizePx = labelSize,
                        .color = palette::kText,
                        .anchor = Anchor::kRight});
}

double firstRowUnder(const PixelRect& plot, const AxisSpec& x, const AxesLayout& l,
                     const Typesetting& t) {
  return plot.y + plot.height + xLabelDrop(x, l, t) +
         (x.labelled ? textDescent(x.label, t.px(l.axisLabelSize)) : 0) + t.px(l.legendGap) +
         kAscent * t.px(l.legendSize);
}

double roomForRows(int rows, const AxesLayout& l, const Typesetting& t) {
  if (rows <= 0) return 0;
  return t.px(l.legendGap) + kAscent * t.px(l.legendSize) + (rows - 1) * t.px(l.legendRowHeight) +
         kDescent * t.px(l.legendSize);
}

std::vector<std::string> wrapText(const std::string& text, double widthPx, double sizePt,
                                  const Typesetting& t) {
  // Words: split at spaces outside $...$ (an escaped \$ is no delimiter).
  std::vector<std::string> words;
  std::string word;
  bool math = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == '$') {
      word += text.substr(i, 2);
      ++i;
      continue;
    }
    if (c == '$') math = !math;
    if (c == ' ' && !math) {
      if (!word.empty()) words.push_back(word);
      word.clear();
      continue;
    }
    word += c;
  }
  if (!word.empty()) words.push_back(word);
  std::vector<std::string> lines;
  for (const std::string& w : words) {
    if (!lines.empty() && t.textWidth(lines.back() + " " + w, sizePt) <= widthPx) {
      lines.back() += " " + w;
    } else {
      lines.push_back(w);
    }
  }
  return lines;
}

int titleLines(const std::string& title, const PixelRect& rect, const AxesLayout& l,
               const Typesetting& t) {
  if (title.empty()) return 0;
  const double width = rect.width - 2 * t.px(l.edge);
  return std::min<int>(2, static_cast<int>(wrapText(title, width, l.titleSize, t).size()));
}

void describeTitle(const std::string& title, const PixelRect& plot, const PixelRect& rect,
                   const AxesLayout& l, const Typesetting& t, Frame& out) {
  if (title.empty()) return;
  const double labelSize = t.px(l.titleSize), leading = t.px(kTitleLeading * l.titleSize);
  const double width = rect.width - 2 * t.px(l.edge);
  std::vector<std::string> lines = wrapText(title, width, l.titleSize, t);
  // Beyond two lines, the rest on the second, cut short there.
  while (lines.size() > 2) {
    lines[1] += " " + lines[2];
    lines.erase(lines.begin() + 2);
  }
  double widest = 0;
  for (const std::string& line : lines) widest = std::max(widest, t.textWidth(line, l.titleSize));
  const double top =
      plot.y - std::max(0.5 * textHeight("0", t.px(l.tickLabelSize)), t.px(l.markerRoom));
  // Over the plot's left edge where it fits, else as far left as it must.
  const double x = std::max(rect.x + t.px(l.edge),
                            std::min(plot.x, rect.x + rect.width - t.px(l.edge) - widest));
  const double lastBaseline = top - t.px(l.titleGap) - textDescent(title, labelSize);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Label label{.text = lines[i],
                .position = {x, lastBaseline - static_cast<double>(lines.size() - 1 - i) * leading},
                .sizePx = labelSize,
                .color = palette::kText,
                .anchor = Anchor::kLeft};
    label.maxWidthPx = rect.x + rect.width - t.px(l.edge) - x;
    out.labels.push_back(std::move(label));
  }
}

namespace {

struct PlacedEntry {
  LegendEntry entry;
  double x = 0;  // from the legend's left edge
  int row = 0;
};

// Entries in rows `width` wide: each as wide as its text measures, a new row
// when one would pass the width. A note (text alone) takes rows of its own,
// wrapped to the width.
std::vector<PlacedEntry> placeLegend(const std::vector<LegendEntry>& entries, double width,
                                     const AxesLayout& l, const Typesetting& t) {
  std::vector<PlacedEntry> placed;
  int row = 0;
  double x = 0;
  for (const LegendEntry& e : entries) {
    const bool note = !e.marker && !e.line && !e.box;
    if (note) {
      if (x > 0) ++row;
      for (const std::string& line : wrapText(e.text, width, l.legendSize, t)) {
        LegendEntry part = e;
        part.text = line;
        placed.push_back({std::move(part), 0, row++});
      }
      x = 0;
      continue;
    }
    const double w = entryWidth(e, l, t);
    if (x > 0 && x + w - t.px(kEntryGap) > width) {
      ++row;
      x = 0;
    }
    placed.push_back({e, x, row});
    x += w;
  }
  return placed;
}

}  // namespace

int legendRows(const std::vector<LegendEntry>& entries, double width, const AxesLayout& l,
               const Typesetting& t) {
  const std::vector<PlacedEntry> placed = placeLegend(entries, width, l, t);
  return placed.empty() ? 0 : placed.back().row + 1;
}

int describeLegendRows(const std::vector<LegendEntry>& entries, const Vec2& origin, double wrapAt,
                       const AxesLayout& l, const Typesetting& t, View& marks, Frame& out) {
  const std::vector<PlacedEntry> placed = placeLegend(entries, wrapAt - origin.x(), l, t);
  const double size = t.px(l.legendSize);
  for (const PlacedEntry& p : placed) {
    const LegendEntry& e = p.entry;
    const double x = origin.x() + p.x, y = origin.y() + p.row * t.px(l.legendRowHeight);
    // The symbol's centre at the middle of the text's x-height.
    const double middle = y - 0.33 * size;
    if (e.marker) {
      Marker m = *e.marker;
      m.center = toWorld({x + 0.5 * t.px(kMarkerSample), middle});
      marks.shapes.emplace_back(m);
    } else if (e.line) {
      Polyline sample = *e.line;
      sample.points = {toWorld({x, middle}), toWorld({x + t.px(kLineSample), middle})};
      marks.shapes.emplace_back(std::move(sample));
    } else if (e.box) {
      const double half = 0.5 * t.px(kMarkerSample);
      marks.shapes.emplace_back(
          Box{toWorld({x, middle + half}), toWorld({x + 2 * half, middle - half}), *e.box});
    }
    Label text{.text = e.text,
               .position = {x + symbolWidth(e, t), y},
               .sizePx = size,
               .color = e.textColor,
               .anchor = Anchor::kLeft};
    // An entry wider than the whole row is cut there, not run off the figure.
    text.maxWidthPx = std::max(1.0, wrapAt - text.position.x());
    out.labels.push_back(std::move(text));
  }
  return placed.empty() ? 0 : placed.back().row + 1;
}

void describeSurround(const PixelRect& plot, const PixelRect& rect, const Margins& margins,
                      const AxisSpec& x, const AxisSpec& y, const std::string& title,
                      const std::string& subtitle, const std::vector<LegendEntry>& legend,
                      const AxesLayout& l, const Typesetting& t, Frame& out) {
  View pixels = pixelView(rect);
  describeAxes(plot, x, y, l, t, pixels, out);
  describeTitle(title, plot, rect, l, t, out);
  double baseline = firstRowUnder(plot, x, l, t);
  const double left = rect.x + margins.left, right = rect.x + rect.width - t.px(l.edge);
  if (!subtitle.empty()) {
    Label line{.text = subtitle,
               .position = {left, baseline},
               .sizePx = t.px(l.legendSize),
               .color = palette::kSubtleText,
               .anchor = Anchor::kLeft};
    line.maxWidthPx = right - left;
    out.labels.push_back(std::move(line));
    baseline += t.px(l.legendRowHeight);
  }
  describeLegendRows(legend, {left, baseline}, right, l, t, pixels, out);
  out.views.push_back(std::move(pixels));
}

double Typesetting::textWidth(const std::string& text, double sizePt) const {
  const double sizePx = px(sizePt);
  return metrics ? metrics->width(text, sizePx) : estimatedTextWidth(text, sizePx);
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

}  // namespace spp::frame
