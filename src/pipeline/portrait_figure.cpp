#include "pipeline/portrait_figure.h"

#include <cmath>

#include "frame/captions.h"
#include "frame/palette.h"
#include "frame/text_format.h"
#include "output/png_writer.h"
#include "render/renderer.h"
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
    if (starts.size() > 1) curve.label = "from " + describeStart(run.equations, starts[i]);
    p.curves.push_back(std::move(curve));
  }
  return p;
}

void writePortraitFigure(const std::vector<scene::Scene>& scenes, const std::string& path,
                         int width, int height) {
  const int n = static_cast<int>(scenes.size());
  const int cols = n <= 3 ? n : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  frame::Frame figure;
  figure.width = width;
  figure.height = height;
  figure.background = frame::palette::kBackground;
  // Sizes follow the panel's height, as they would in a single plot of it.
  const double panelW = static_cast<double>(width) / cols,
               panelH = static_cast<double>(height) / rows;
  const double u = std::min(panelH / 900.0, panelW / 1200.0);
  for (int i = 0; i < n; ++i) {
    frame::PhasePortrait p = scenePortrait(scenes[static_cast<std::size_t>(i)]);
    if (n > 1) p.panelLabel = std::string("(") + static_cast<char>('a' + i) + ")";
    const frame::PixelRect rect{(i % cols) * panelW, (i / cols) * panelH, panelW, panelH};
    const scene::Scene& s = scenes[static_cast<std::size_t>(i)];
    p.subtitle = frame::parameterLine({s.displayTitle(), s.run.parameters, s.run.equations});
    frame::describePhasePortrait(p, rect, u, figure);
  }
  render::Renderer renderer(width, height, render::Antialias::kAnalytic);
  const std::vector<std::uint8_t>& pixels = renderer.draw(figure);
  // A still figure: worth the slower, smaller compression.
  output::writePng(path, pixels.data(), width, height, 6);
}

}  // namespace spp::pipeline
