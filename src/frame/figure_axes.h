#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frame/frame.h"

// What every figure has around its plot, shared by the phase portraits, the
// phase diagrams and the scans: the plot's place in the figure, the frame
// around it, ticks and their labels, axis labels, the title and a legend.
//
// The typographic scale: every size below is pixels at scale 1 and every
// function takes the figure's scale u (--scale; 1 by default). Sizes do not
// follow the figure's pixel size: a larger figure has more room, a figure at
// scale 2 and twice the size is the same figure, sharper. At scale 1 text is
// 15 px (tick labels, legends) and 18 px (axis labels, titles), as a
// matplotlib figure at 100 dpi sets its 10.5 and 13 points.
namespace spp::frame {

// One figure kind's sizes: where the plot sits and how far each part stands
// from it.
struct AxesLayout {
  double left = 82, right = 24, top = 40, bottom = 78;  // margins around the plot
  double lineWidth = 1.2;                               // the frame and the tick marks
  double tickLength = 6;
  double tickLabelSize = 15;
  double tickLabelDrop = 19;  // x tick labels' baseline below the tick's end
  double tickLabelGap = 6;    // y tick labels' right end left of the tick's end
  double axisLabelSize = 18;
  double xLabelDrop = 46;   // the x axis label's baseline below the tick's end
  double yLabelShift = 54;  // the y axis label's centre left of the tick's end
  double titleSize = 18;
  double titleRise = 12;        // the title's baseline above the plot
  double legendSize = 15;       // legend text
  double legendRowHeight = 22;  // one legend row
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
};

// Ticks at a nice step (1, 2 or 5 times a power of ten) over [from, to],
// about `targetCount` of them, labelled with `digits` significant digits.
std::vector<Tick> niceTicks(double from, double to, double targetCount, int digits = 3);

// The plot within `rect` after the margins (the legend's extra rows below
// added to the bottom margin).
PixelRect plotArea(const PixelRect& rect, const AxesLayout& layout, double u,
                   double extraBottom = 0);

// The largest plot of a data box of dataWidth x dataHeight at one scale on
// both axes, centred in the space the margins leave; `pixelsPerUnit` is set
// to that scale.
PixelRect equalScalePlot(const PixelRect& rect, const AxesLayout& layout, double u,
                         double extraBottom, double dataWidth, double dataHeight,
                         double& pixelsPerUnit);

// The frame around the plot as a closed line through the four corners, given
// in the view's own coordinates.
Polyline plotFrame(const Vec2& lowerLeft, const Vec2& upperRight, const AxesLayout& layout,
                   double u);

// Tick marks outside the plot (into `marks`, a view of the figure whose
// world is pixels, see pixelView) and their labels, then the axis labels.
void describeAxes(const PixelRect& plot, const AxisSpec& x, const AxisSpec& y,
                  const AxesLayout& layout, double u, View& marks, Frame& out);

// The title, left-aligned above the plot, cut short to the plot's width.
void describeTitle(const std::string& title, const PixelRect& plot, const AxesLayout& layout,
                   double u, Frame& out);

// A legend entry: a marker, a short line, a filled box, or nothing, before its text.
struct LegendEntry {
  std::optional<Marker> marker;  // centre and size set by the legend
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

// How wide a legend entry's text is, near enough to lay entries out in rows
// (the frame layer has no font): 0.56 em a character.
double estimatedTextWidth(const std::string& text, double sizePx);

// Entries in rows from `origin` (the first row's text baseline), each as
// wide as its text, a new row when one would pass `wrapAt`. Returns the
// rows used.
int describeLegendRows(const std::vector<LegendEntry>& entries, const Vec2& origin, double wrapAt,
                       const AxesLayout& layout, double u, View& marks, Frame& out);

// How many rows those entries take: for the room left under a plot.
int legendRows(const std::vector<LegendEntry>& entries, double width, const AxesLayout& layout,
               double u);

}  // namespace spp::frame
