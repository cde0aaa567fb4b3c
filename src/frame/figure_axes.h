#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frame/frame.h"

// What every figure has around its plot, shared by the phase portraits, the
// phase diagrams and the scans: the plot's place in the figure, the frame
// around it, ticks and their labels, axis labels, the title and a legend.
// Sizes are pixels at scale 1; every function takes the figure's scale u.
namespace spp::frame {

// One figure kind's sizes: where the plot sits and how far each part stands
// from it.
struct AxesLayout {
  double left = 112, right = 30, top = 60, bottom = 150;  // margins around the plot
  double lineWidth = 1.5;                                 // the frame and the tick marks
  double tickLength = 7;
  double tickLabelSize = 16;
  double tickLabelDrop = 20;  // x tick labels' baseline below the tick's end
  double tickLabelGap = 6;    // y tick labels' right end left of the tick's end
  double axisLabelSize = 22;
  double xLabelDrop = 50;   // the x axis label's baseline below the tick's end
  double yLabelShift = 74;  // the y axis label's centre left of the tick's end
  double titleSize = 18;
  double titleRise = 18;  // the title's baseline above the plot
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

// The title, left-aligned above the plot.
void describeTitle(const std::string& title, const PixelRect& plot, const AxesLayout& layout,
                   double u, Frame& out);

// A legend entry: a marker, or a short line, or neither, before its text.
struct LegendEntry {
  std::optional<Marker> marker;  // centre and size set by the legend
  std::optional<Polyline> line;  // points set by the legend
  std::string text;
  Color textColor;
};

// Entries in rows under the plot from `origin` (a text baseline): each
// entry takes `advance` pixels, a new row when one would pass `wrapAt`.
struct LegendRows {
  Vec2 origin;
  double wrapAt = 0;
  double markerAdvance = 255, lineAdvance = 260, rowHeight = 26, textSize = 15;
};
void describeLegendRows(const std::vector<LegendEntry>& entries, const LegendRows& rows, double u,
                        View& marks, Frame& out);

// Texts only, one a line, right-aligned at `origin` (the first baseline).
void describeLegendColumn(const std::vector<LegendEntry>& entries, const Vec2& origin,
                          double lineHeight, double textSize, double u, Frame& out);

}  // namespace spp::frame
