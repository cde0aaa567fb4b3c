#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frame/frame.h"
#include "frame/typesetting.h"

// What every figure has around its plot, shared by the phase portraits, the
// phase diagrams, the scans and the traces: the plot's place in the figure,
// the frame around it, ticks and their labels, axis labels, the title and a
// legend.
//
// Every size is in points (frame/typesetting.h): 7 pt tick labels and
// legends, 8 pt axis labels and titles, 0.75 pt lines, as a journal prints a
// figure at its column's width. The margins are not fixed: they are what the
// labels measure (their widths from the font), so that no label touches a
// tick label or the figure's edge at any size.
namespace spp::frame {

// One figure kind's sizes, points.
struct AxesLayout {
  double lineWidth = 0.75;  // the frame and the tick marks
  double tickLength = 3;
  double tickLabelSize = 7;
  double tickGap = 2;  // from a tick's end to its label
  double axisLabelSize = 8;
  double labelGap = 3;  // from the tick labels to the axis label
  double titleSize = 8;
  double titleGap = 4;  // from the title to what stands on the plot's top
  double legendSize = 7;
  double legendRowHeight = 10;  // one legend row (or a line under the plot)
  double legendGap = 4;         // from the x axis label to the first row under it
  double edge = 3;              // from the figure's edge to anything on it
  double markerRoom = 4;        // half a marker, that stands on the plot's edges whole
  double rightReserve = 0;      // room right of the plot for something else (a trace's forces)
};

// A tick at a data value, with its label.
struct Tick {
  double at;
  std::string label;
};

// One axis: its data range across the plot, its ticks, its label.
struct AxisSpec {
  double from = 0, to = 1;
  std::vector<Tick> ticks;
  std::string label;
  // False: tick marks without labels, no axis label (an axis shared with the
  // panel beside or below, that labels it).
  bool labelled = true;
};

// Ticks at a nice step (1, 2 or 5 times a power of ten) over [from, to],
// about `targetCount` of them, labelled with `digits` significant digits.
std::vector<Tick> niceTicks(double from, double to, double targetCount, int digits = 3);

// The room around a plot, pixels.
struct Margins {
  double left = 0, right = 0, top = 0, bottom = 0;
};

// What the axes' ticks, labels and the title's lines (0: none) take around
// the plot, measured, with the figure's edge clear of all of it.
Margins axesMargins(const AxisSpec& x, const AxisSpec& y, int titleLines, const AxesLayout& layout,
                    const Typesetting& type);

// The text in lines no wider than `widthPx` at `sizePt`, broken at spaces
// (never within $...$ markup); a word wider than the width stands alone.
std::vector<std::string> wrapText(const std::string& text, double widthPx, double sizePt,
                                  const Typesetting& type);

// The lines a title takes over `rect`: the figure's width less its edges,
// two at most (the second cut short where even two do not hold it).
int titleLines(const std::string& title, const PixelRect& rect, const AxesLayout& layout,
               const Typesetting& type);

// The plot within `rect` after the margins, `extraBottom` pixels more below
// (legend rows).
PixelRect plotArea(const PixelRect& rect, const Margins& margins, double extraBottom = 0);

// The largest plot of a data box of dataWidth x dataHeight at one scale on
// both axes, centred in the space the margins leave; `pixelsPerUnit` is set
// to that scale.
PixelRect equalScalePlot(const PixelRect& rect, const Margins& margins, double extraBottom,
                         double dataWidth, double dataHeight, double& pixelsPerUnit);

// The frame around the plot as a closed line through the four corners, given
// in the view's own coordinates.
Polyline plotFrame(const Vec2& lowerLeft, const Vec2& upperRight, const AxesLayout& layout,
                   const Typesetting& type);

// Tick marks outside the plot (into `marks`, a view of the figure whose
// world is pixels, see pixelView) and their labels, then the axis labels:
// the x label under the x tick labels, the y label left of the widest y tick
// label.
void describeAxes(const PixelRect& plot, const AxisSpec& x, const AxisSpec& y,
                  const AxesLayout& layout, const Typesetting& type, View& marks, Frame& out);

// The baseline of the first row under the axes (a legend, a parameter line),
// pixels: under the x axis label.
double firstRowUnder(const PixelRect& plot, const AxisSpec& x, const AxesLayout& layout,
                     const Typesetting& type);

// The room rows under the axes take: `rows` of them and the gap above.
double roomForRows(int rows, const AxesLayout& layout, const Typesetting& type);

// The title, left-aligned above the plot, in titleLines lines; cut short
// only where two lines across the figure do not hold it.
void describeTitle(const std::string& title, const PixelRect& plot, const PixelRect& rect,
                   const AxesLayout& layout, const Typesetting& type, Frame& out);

struct LegendEntry;

// What every plot has around it, in a view of the figure's pixels pushed
// onto `out`: the axes (describeAxes), the title above (describeTitle), and
// under the axes a grey subtitle (a parameter line; empty: none) and the
// legend's rows, both from the left margin, not the plot: a plot centred at
// one scale keeps the width the rows were counted in.
void describeSurround(const PixelRect& plot, const PixelRect& rect, const Margins& margins,
                      const AxisSpec& x, const AxisSpec& y, const std::string& title,
                      const std::string& subtitle, const std::vector<LegendEntry>& legend,
                      const AxesLayout& layout, const Typesetting& type, Frame& out);

// A legend entry: a marker, a short line, a filled box, or nothing, before its text.
struct LegendEntry {
  std::optional<Marker> marker;  // centre set by the legend
  std::optional<Polyline> line;  // points set by the legend
  std::string text;
  Color textColor;
  std::optional<Color> box;  // a shaded region's colour
};

inline constexpr Color kLegendText{0.133f, 0.133f, 0.133f, 1};
inline LegendEntry markerEntry(const Marker& m, std::string text) {
  return {.marker = m,
          .line = std::nullopt,
          .text = std::move(text),
          .textColor = kLegendText,
          .box = std::nullopt};
}
inline LegendEntry lineEntry(const Polyline& l, std::string text) {
  return {.marker = std::nullopt,
          .line = l,
          .text = std::move(text),
          .textColor = kLegendText,
          .box = std::nullopt};
}
inline LegendEntry boxEntry(const Color& c, std::string text) {
  return {.marker = std::nullopt,
          .line = std::nullopt,
          .text = std::move(text),
          .textColor = kLegendText,
          .box = c};
}
// A legend row of text alone (a note on the symbols).
inline LegendEntry noteEntry(std::string text) {
  return {.marker = std::nullopt,
          .line = std::nullopt,
          .text = std::move(text),
          .textColor = kLegendText,
          .box = std::nullopt};
}

// Entries in rows from `origin` (the first row's text baseline), each as
// wide as its text measures, a new row when one would pass `wrapAt`.
// Returns the rows used.
int describeLegendRows(const std::vector<LegendEntry>& entries, const Vec2& origin, double wrapAt,
                       const AxesLayout& layout, const Typesetting& type, View& marks, Frame& out);

// How many rows those entries take in `width` pixels: for the room left under a plot.
int legendRows(const std::vector<LegendEntry>& entries, double width, const AxesLayout& layout,
               const Typesetting& type);

// The ascent and descent of a line of text (math_text.h markup: a
// superscript rises above, a subscript drops below), pixels at `sizePx`.
double textAscent(const std::string& text, double sizePx);
double textDescent(const std::string& text, double sizePx);

}  // namespace spp::frame
