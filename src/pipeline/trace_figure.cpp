#include "pipeline/trace_figure.h"

#include <algorithm>
#include <charconv>

#include "scene/input_error.h"
#include "scene/limits.h"
#include "simulation/run.h"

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
std::string number(double x) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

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

std::pair<int, int> writeTraceFigure(const scene::Scene& scene, double from, double to,
                                     const std::string& path, std::optional<int> width,
                                     std::optional<int> height, double scale) {
  const frame::TraceFigure trace = sceneTrace(scene, from, to);
  const auto [w, h] = frame::traceFigureSize(trace, width, height, scale);
  frame::Frame figure = blankFigure({.width = w, .height = h, .scale = scale});
  frame::describeTraceFigure(trace, {0, 0, static_cast<double>(w), static_cast<double>(h)}, scale,
                             figure);
  writeFigure(figure, path);
  return {w, h};
}

}  // namespace spp::pipeline
