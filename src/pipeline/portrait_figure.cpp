#include "pipeline/portrait_figure.h"

#include <algorithm>
#include <cmath>

#include "frame/captions.h"
#include "frame/palette.h"
#include "frame/text_format.h"
#include "pipeline/classify_run.h"
#include "simulation/run.h"

namespace spp::pipeline {
namespace {

// Fine enough that a loop of period ~10 is drawn smooth.
constexpr double kCurveSpacing = 0.01;

std::vector<frame::Vec2> attractor(const simulation::RunSpec& run) {
  std::vector<frame::Vec2> points;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    points.emplace_back(s.polar.phi, s.polar.psi);
  };
  simulation::run(run, kCurveSpacing, callbacks);
  return points;
}

std::string describeStart(simulation::Equations equations, const simulation::InitialState& init) {
  using frame::formatNumber;
  if (equations == simulation::Equations::kFull) {
    return "v = (" + formatNumber(init.v[0], 3) + ", " + formatNumber(init.v[1], 3) + "), S = (" +
           formatNumber(init.S[0], 3) + ", " + formatNumber(init.S[1], 3) + ")";
  }
  return "\u03c6 = " + formatNumber(init.phi, 3) + ", \u03c8 = " + formatNumber(init.psi, 3);
}

// Several curves are told apart by the motion each reaches, as the paper's
// legends do, with its start as the classifier cannot name it.
std::string attractorName(const simulation::RunSpec& run) {
  // A few times the scene's own window: a coexistence scene is set up to
  // settle within it.
  const double limit = 4.0 * simulation::endTime(run);
  const analysis::Classification c = classifyRun(run, limit);
  if (c.settled && c.motion != analysis::Motion::kUnclassified) {
    return std::string(analysis::toString(c.motion));
  }
  return "from " + describeStart(run.equations, run.initial) + " (not settled)";
}

}  // namespace

frame::PhasePortrait scenePortrait(const scene::Scene& scene) {
  frame::PhasePortrait p =
      frame::reducedEquationsPortrait(scene.run.parameters, scene.portrait.elements);
  p.title = scene.displayTitle();
  std::vector<simulation::InitialState> starts = {scene.run.initial};
  starts.insert(starts.end(), scene.portrait.initial.begin(), scene.portrait.initial.end());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    simulation::RunSpec run = scene.run;
    run.initial = starts[i];
    frame::PhaseCurve curve;
    curve.points = attractor(run);
    curve.color = frame::curveColor(i);
    if (starts.size() > 1) curve.label = attractorName(run);
    p.curves.push_back(std::move(curve));
  }
  // Two attractors of one name (the left- and right-moving circular drifts
  // of Fig 10(c)) are told apart by the way phi winds.
  std::vector<std::string> names;
  for (const frame::PhaseCurve& c : p.curves) names.push_back(c.label);
  for (frame::PhaseCurve& c : p.curves) {
    const auto same = std::count(names.begin(), names.end(), c.label);
    if (c.label.empty() || same < 2 || c.points.size() < 2) continue;
    // The winding of phi, its steps taken the short way round (the points
    // may be folded onto [0, 2 pi)).
    double wound = 0;
    for (std::size_t i = 1; i < c.points.size(); ++i)
      wound += std::remainder(c.points[i].x() - c.points[i - 1].x(), 2 * M_PI);
    if (std::abs(wound) > 1.0) c.label += wound > 0 ? ", \u03c6 increasing" : ", \u03c6 decreasing";
  }
  return p;
}

std::pair<int, int> portraitGrid(std::size_t count) {
  const int n = std::max(1, static_cast<int>(count));
  const int cols = n <= 3 ? n : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  return {cols, (n + cols - 1) / cols};
}

FigureShape portraitShape(std::size_t count) {
  const auto [cols, rows] = portraitGrid(count);
  // A panel's plot, its axes and a legend row or two under it.
  constexpr double kPanelHeightOverWidth = 0.85;
  return {.widthPt = count > 1 ? scene::kPageWidthPt : scene::kColumnWidthPt,
          .heightOverWidth = kPanelHeightOverWidth * rows / cols};
}

void writePortraitFigure(const std::vector<scene::Scene>& scenes, const std::string& path,
                         const FigureSize& size) {
  const int n = static_cast<int>(scenes.size());
  const auto [cols, rows] = portraitGrid(scenes.size());
  const FigureType type;
  frame::Frame figure = blankFigure(size);
  const double panelW = static_cast<double>(size.width) / cols,
               panelH = static_cast<double>(size.height) / rows;
  std::vector<frame::PhasePortrait> panels;
  std::vector<int> rowLegend(static_cast<std::size_t>(rows), 0);
  auto rectOf = [&](int i) {
    return frame::PixelRect{(i % cols) * panelW, (i / cols) * panelH, panelW, panelH};
  };
  for (int i = 0; i < n; ++i) {
    const scene::Scene& s = scenes[static_cast<std::size_t>(i)];
    frame::PhasePortrait p = scenePortrait(s);
    if (n > 1) p.panelLabel = std::string("(") + static_cast<char>('a' + i) + ")";
    p.subtitle = frame::parameterLine(
        {.title = s.displayTitle(), .parameters = s.run.parameters, .equations = s.run.equations});
    int& most = rowLegend[static_cast<std::size_t>(i / cols)];
    most = std::max(most, frame::portraitLegendRows(p, rectOf(i), type.at(size)));
    panels.push_back(std::move(p));
  }
  // Plots side by side share their height, whatever their legends.
  for (int i = 0; i < n; ++i) {
    frame::PhasePortrait& p = panels[static_cast<std::size_t>(i)];
    p.legendRows = rowLegend[static_cast<std::size_t>(i / cols)];
    frame::describePhasePortrait(p, rectOf(i), type.at(size), figure);
  }
  writeFigure(figure, path);
}

}  // namespace spp::pipeline
