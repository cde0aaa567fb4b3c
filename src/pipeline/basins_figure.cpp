#include "pipeline/basins_figure.h"

#include <algorithm>

#include "frame/captions.h"
#include "frame/text_format.h"
#include "model/polar_view.h"

namespace spp::pipeline {
namespace {

frame::Vec2 planeOf(simulation::Equations equations, const simulation::InitialState& s) {
  if (equations != simulation::Equations::kFull) return {s.phi, s.psi};
  model::PolarView polar;
  const model::PolarState p = polar(s.v[0], s.v[1], s.S[0], s.S[1]);
  return {p.phi, p.psi};
}

std::string nameOf(const Basins& b, std::size_t i) {
  const analysis::Classification& c = b.attractors[i].motion;
  std::string name(analysis::toString(c.motion));
  const bool shared =
      std::count_if(b.attractors.begin(), b.attractors.end(),
                    [&](const Attractor& a) { return a.motion.motion == c.motion; }) > 1;
  if (shared) {
    if (c.period)
      name += ", T = " + frame::formatNumber(*c.period, 4);
    else if (c.phi)
      name += ", \u03c6 = " + frame::formatNumber(*c.phi, 3);
    else
      name += " " + std::to_string(i + 1);
  }
  if (!c.settled) name += " (not settled)";
  return name;
}

}  // namespace

frame::BasinsFigure describeBasins(const scene::Scene& scene,
                                   const std::vector<simulation::InitialState>& starts,
                                   const Basins& basins) {
  frame::BasinsFigure f;
  f.title = "Basins: " + scene.displayTitle();
  f.subtitle = frame::parameterLine({.title = scene.displayTitle(),
                                     .parameters = scene.run.parameters,
                                     .equations = scene.run.equations});
  f.samples = basins.samples;
  for (std::size_t i = 0; i < basins.attractors.size(); ++i)
    f.groups.push_back({nameOf(basins, i), {}});
  for (std::size_t j = 0; j < starts.size(); ++j) {
    const frame::Vec2 at = planeOf(scene.run.equations, starts[j]);
    const int g = basins.attractorOf[j];
    if (g < 0)
      f.failed.push_back(at);
    else
      f.groups[static_cast<std::size_t>(g)].starts.push_back(at);
  }
  return f;
}

FigureShape basinsShape() { return {.widthPt = scene::kColumnWidthPt, .heightOverWidth = 0.8}; }

void writeBasinsFigure(const frame::BasinsFigure& figure, const std::string& path,
                       const FigureSize& size) {
  writeOnePlot(size, path,
               [&](const frame::PixelRect& rect, const frame::Typesetting& type,
                   frame::Frame& out) { frame::describeBasinsFigure(figure, rect, type, out); });
}

}  // namespace spp::pipeline
