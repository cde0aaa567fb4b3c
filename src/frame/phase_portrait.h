#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/phase_fixed_points.h"
#include "frame/frame.h"
#include "frame/typesetting.h"
#include "model/parameters.h"

namespace spp::frame {

// One trajectory in the phi-psi plane: points (phi, psi) in time order, any
// range (they are folded onto [0, 2 pi) x [0, pi) and broken where they wrap).
struct PhaseCurve {
  std::vector<Vec2> points;
  Color color;
  std::string label;   // for the legend; empty: not listed
  double widthPt = 1;  // points
};

// Which parts of the reduced equations a plot shows, and its shape
// ([portrait] keys).
struct PortraitElements {
  bool directionField = true;
  bool nullclines = false;
  bool fixedPoints = true;
  // The plot's width over its height; 0: whatever fills the panel. 2 puts phi
  // and psi at one scale.
  double aspect = 0;
};

// What a phi-psi plot shows. The flow (F, G) of the reduced equations, where
// given, draws the direction field and the nullclines.
struct PhasePortrait {
  std::string title;
  std::string subtitle;    // under the plot: the parameters
  std::string panelLabel;  // "(a)", ...; empty for a single plot
  std::vector<PhaseCurve> curves;
  std::vector<analysis::PhaseFixedPoint> fixedPoints;
  std::function<Eigen::Vector2d(double phi, double psi)> flow;
  bool directionField = true;
  bool nullclines = false;
  double aspect = 0;            // as PortraitElements::aspect
  std::optional<Vec2> current;  // the state now, in animations
  // Room for at least this many legend rows: panels side by side keep their
  // plots aligned when their legends differ.
  int legendRows = 0;
  // False: the axis's ticks unlabelled, shared with the panel beside (y) or below (x).
  bool xLabels = true, yLabels = true;
};

// The plot within `rect` (pixels): frame, ticks at multiples of pi/2 labelled
// 0, pi/2, pi, 3pi/2, 2pi, axis labels phi and psi, title, legend. The world
// of its view is the (phi, psi) plane at one scale on both axes.
void describePhasePortrait(const PhasePortrait& portrait, const PixelRect& rect,
                           const Typesetting& type, Frame& out);

// The legend rows the plot needs in `rect`.
int portraitLegendRows(const PhasePortrait& portrait, const PixelRect& rect,
                       const Typesetting& type);

// A plot of the reduced equations at these parameters: their flow (for the
// direction field and nullclines) and their fixed points, as `show` asks; no
// curves, no title.
PhasePortrait reducedEquationsPortrait(const model::Parameters& parameters,
                                       const PortraitElements& show);

// Splits a curve where it wraps around the torus, so that no segment crosses the plot.
std::vector<std::vector<Vec2>> foldOntoTorus(const std::vector<Vec2>& points);

// Colours for several curves, distinct for colour-blind viewers (Okabe-Ito).
Color curveColor(std::size_t i);

}  // namespace spp::frame
