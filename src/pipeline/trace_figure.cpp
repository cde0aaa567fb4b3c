#include "pipeline/trace_figure.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "scene/input_error.h"
#include "scene/limits.h"
#include "simulation/run.h"
#include "util/number_text.h"

namespace spp::pipeline {
namespace {

// Fine enough that a loop of period ~10 is drawn smooth, and at least a
// thousand samples over a short window.
constexpr double kTraceSpacing = 0.01;
constexpr double kMinTraceSamples = 1000;

double spacingOf(double from, double to) {
  return std::min(kTraceSpacing, (to - from) / kMinTraceSamples);
}

// The shortest text that reads back to the same double: "520", "0.25".
std::string number(double x) { return util::exactNumberText(x); }

}  // namespace

std::pair<double, double> traceWindow(const scene::Scene& scene, const TraceWindow& w) {
  const double sceneFrom = scene.run.time.transient,
               sceneTo = scene.run.time.transient + scene.run.time.duration;
  if (!w.from && !w.to && !(sceneTo > sceneFrom)) {
    throw scene::InputError(scene.where("time.duration"), "time.duration",
                            "a trace needs a time window: duration must be > 0 (or give --from "
                            "and --to)");
  }
  const double from = w.from.value_or(sceneFrom), to = w.to.value_or(sceneTo);
  const char* toOption = w.to ? "--to" : "--from";
  if (w.from) {
    if (const auto problem = scene::rangeProblem(from, scene::kTimeSpan))
      throw scene::InputError({.origin = "--from"}, "", *problem);
  }
  if (w.to) {
    if (const auto problem = scene::rangeProblem(to, scene::kTimeSpan))
      throw scene::InputError({.origin = "--to"}, "", *problem);
  }
  if (!(to > from)) {
    throw scene::InputError(
        {.origin = toOption}, "",
        !w.to ? "must be before the scene's end, transient + duration = " + number(to) + ", got " +
                    number(from)
        : w.from
            ? "must be after --from (" + number(from) + "), got " + number(to)
            : "must be after the scene's time.transient (" + number(from) + "), got " + number(to));
  }
  const double samples = (to - from) / spacingOf(from, to);
  if (samples > scene::kMaxStoredSamples) {
    const std::string message = "a trace keeps a sample every " + number(kTraceSpacing) + ": " +
                                scene::formatCount(samples) + " samples from " + number(from) +
                                " to " + number(to) + ", more than " +
                                scene::formatCount(scene::kMaxStoredSamples);
    if (!w.from && !w.to)
      throw scene::InputError(scene.where("time.duration"), "time.duration", message);
    throw scene::InputError({.origin = w.to ? "--to" : "--from"}, "", message);
  }
  return {from, to};
}

frame::TraceFigure sceneTrace(const scene::Scene& scene, double from, double to) {
  frame::TraceFigure t;
  t.title = scene.displayTitle();
  t.caption = {.title = scene.displayTitle(),
               .parameters = scene.run.parameters,
               .equations = scene.run.equations};
  t.deformationScale = scene.render.particle.deformationScale;
  simulation::RunSpec run = scene.run;
  run.time.transient = from;
  run.time.duration = to - from;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) { t.samples.push_back(s); };
  simulation::run(run, spacingOf(from, to), callbacks);
  return t;
}

FigureSize traceFigureSize(const frame::TraceFigure& trace, const FigureSizeRequest& r,
                           const FigureType& type) {
  // Lengths unless a side is given in pixels.
  const bool physical = !(r.width && !r.width->physical) && !(r.height && !r.height->physical);
  const double perPoint = physical ? r.dpi / 72.0 : 1.0;
  auto pixels = [&](const std::optional<scene::FigureLength>& side) -> std::optional<int> {
    if (!side) return std::nullopt;
    return static_cast<int>(std::lround(side->value * perPoint));
  };
  std::optional<int> width = pixels(r.width), height = pixels(r.height);
  if (!width && !height) width = static_cast<int>(std::lround(scene::kColumnWidthPt * perPoint));
  FigureSize size;
  size.pixelsPerPoint = (physical ? perPoint : frame::kScreenPixelsPerPoint) * r.scale;
  size.pagePixelsPerPoint = physical ? perPoint : 0;
  std::tie(size.width, size.height) = frame::traceFigureSize(trace, width, height, type.at(size));
  return size;
}

FigureSize writeTraceFigure(const scene::Scene& scene, double from, double to,
                            const std::string& path, const FigureSizeRequest& request) {
  const frame::TraceFigure trace = sceneTrace(scene, from, to);
  const FigureType type;
  const FigureSize size = traceFigureSize(trace, request, type);
  frame::Frame figure = blankFigure(size);
  frame::describeTraceFigure(
      trace, {0, 0, static_cast<double>(size.width), static_cast<double>(size.height)},
      type.at(size), figure);
  writeFigure(figure, path);
  return size;
}

}  // namespace spp::pipeline
