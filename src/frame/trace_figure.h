#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frame/captions.h"
#include "frame/frame.h"
#include "frame/typesetting.h"
#include "simulation/run.h"

// The real-space trace (the paper's Figs 2, 7 and 10(a)): the path of the
// centre of mass over a time window in the x-y plane, at one scale on both
// axes, with snapshots of the particle, arrows for the direction of
// migration and the external forces with their strengths.
namespace spp::frame {

struct TraceFigure {
  std::string title;
  RunCaption caption;  // the parameter line; its parameters name the forces drawn
  // The window's samples in time order, spaced evenly in time.
  std::vector<simulation::Sample> samples;
  // render.deformation_scale: the snapshots' aspect ratio is exp(k s), as
  // the animation draws the body (frame/body.h).
  double deformationScale = 0.5;
  // The parameter line and time window under the plot; off in a journal's
  // figure, whose caption says them.
  bool parameterLine = true;
};

// How the trace's elements are spread over the path, from its length and
// the plot's extent (traceChoices says how).
struct TraceChoices {
  double pathLength = 0;  // world units
  double bodyRadius = 0;  // of the undeformed snapshot, world units
  int snapshots = 0;      // at even time steps, the first and last sample among them
  int arrows = 0;         // at even arc-length intervals, none on a snapshot
};
TraceChoices traceChoices(const TraceFigure& trace);

// The figure's size in pixels when the command line gives one side or none:
// the plot shaped as the path's box (within limits), the sides given kept.
std::pair<int, int> traceFigureSize(const TraceFigure& trace, std::optional<int> width,
                                    std::optional<int> height, const Typesetting& type);

// The figure within `rect`. What goes into `out`, in order: a view of the
// plot (its camera maps x-y at one scale on both axes onto the plot: the
// path as one Polyline, each snapshot as an Ellipse and its long axis n as a
// Polyline, the direction arrows); a view in pixels with the plot's frame,
// the tick marks and the forces (an Arrow for a force on v, double-headed
// Arrows along the axis of a tensor on S), and the labels (tick labels, "x"
// and "y", the title above the plot, a label "g = 1.2" under each force, and
// the parameter line and the time window under the plot).
void describeTraceFigure(const TraceFigure& trace, const PixelRect& rect, const Typesetting& type,
                         Frame& out);

}  // namespace spp::frame
