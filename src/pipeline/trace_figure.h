#pragma once

#include <optional>
#include <string>

#include "frame/trace_figure.h"
#include "pipeline/figure_output.h"
#include "scene/scene.h"

namespace spp::pipeline {

// The time window of a trace, in simulated time: the scene's [time] window
// (transient to transient + duration) where not given.
struct TraceWindow {
  std::optional<double> from;
  std::optional<double> to;
};

// The window resolved against the scene and checked: from >= 0, to > from,
// to within a billion time units, and no more samples than a curve may keep.
// Throws InputError naming --from or --to (or the scene's [time] key when
// the scene's own window is empty).
std::pair<double, double> traceWindow(const scene::Scene& scene, const TraceWindow& window);

// The scene's path over [from, to] and what the figure says about it.
// Throws SimulationFailure.
frame::TraceFigure sceneTrace(const scene::Scene& scene, double from, double to);

// The trace's figure size: what was asked for, a side not given following
// the path's shape (frame::traceFigureSize); neither given: the journal's
// column wide.
FigureSize traceFigureSize(const frame::TraceFigure& trace, const FigureSizeRequest& request,
                           const FigureType& type);

// `spp trace`: the figure of that trace, written by writeFigure; returns the
// size written.
FigureSize writeTraceFigure(const scene::Scene& scene, double from, double to,
                            const std::string& path, const FigureSizeRequest& request);

}  // namespace spp::pipeline
