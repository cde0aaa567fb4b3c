#pragma once

#include <set>
#include <string>
#include <vector>

#include "analysis/motion_classifier.h"
#include "frame/frame.h"
#include "frame/typesetting.h"

namespace spp::frame {

// The symbols of the paper's Figs 1 and 6.
enum class DiagramSymbol {
  kCross,         // circular or circular-drift
  kDiamond,       // zigzag-1
  kSquare,        // zigzag-2
  kCircle,        // motionless, or straight where straight motions are one symbol
  kTriangleUp,    // straight, n perpendicular to the field
  kTriangleDown,  // straight, n parallel to the field
  kUnclassified,  // none of these: a small grey dot
};
// `byElongation`: straight motions split by n against the field (a tensor on
// S), as Fig 6's triangles; else one circle, as Fig 1's straight-falling.
DiagramSymbol symbolOf(const analysis::Classification& c, bool byElongation);
// One colour a motion, besides the shape (Okabe-Ito).
Color colorOf(DiagramSymbol s);

struct DiagramPoint {
  double x, y;
  std::vector<DiagramSymbol> symbols;  // one per distinct motion found there
};

// A curve in data coordinates; NaN points break it.
struct DiagramLine {
  std::vector<Vec2> points;
  Color color;
  double widthPt = 1;  // points
  std::string label;   // in the legend; empty: not listed
  std::string name;    // in the table of lines (spp diagram --lines): "g*", "saddle-homoclinic"
  bool dotted = false;
  // Points without a break between pairs: line segments (the refined region
  // boundaries), not one polyline.
  bool segments = false;
};

struct PhaseDiagram {
  std::string title, xLabel, yLabel;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double cellX = 0.1, cellY = 0.1;  // the grid's spacing, for the symbols' size
  std::vector<DiagramPoint> points;
  std::vector<DiagramLine> lines;
  // How straight motions are drawn and named: the forces on decide.
  bool straightByElongation = false;
  std::string straightName = "straight";  // "straight-falling" under gravity
  std::string fieldSymbol = "E";          // the tensor field's, for "n ⊥ E"
  // The motions on the diagram: the legend names what each symbol stood for.
  std::set<analysis::Motion> motions;
  // False: the axis's ticks unlabelled, shared with the panel beside (y) or below (x).
  bool xLabels = true, yLabels = true;
  // Room for at least this many legend rows: panels side by side keep their
  // plots aligned when their legends differ.
  int legendRows = 0;
};

// The legend's words for a symbol: the motions it stood for on `d`
// ("circular / circular-drift", "straight-falling / motionless").
std::string symbolMeaning(DiagramSymbol s, const PhaseDiagram& d);

// The legend rows the diagram needs in `rect`.
int diagramLegendRows(const PhaseDiagram& d, const PixelRect& rect, const Typesetting& type);

// Axes with numeric ticks, the symbols (side by side where motions coexist),
// the analytic lines over them, a legend under the plot.
void describePhaseDiagram(const PhaseDiagram& d, const PixelRect& rect, const Typesetting& type,
                          Frame& out);

}  // namespace spp::frame
