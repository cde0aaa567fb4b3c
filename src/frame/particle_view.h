#pragma once

#include <optional>

#include "frame/frame.h"
#include "frame/trail.h"
#include "scene/scene.h"
#include "simulation/run.h"

namespace spp::frame {

// The world rectangle a run covers, for the `fit` camera.
struct PathBounds {
  Vec2 min{INFINITY, INFINITY};
  Vec2 max{-INFINITY, -INFINITY};
  void add(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.x() <= max.x()); }
};

// The camera of the particle view: centred on the particle (`follow`), or
// framing the whole rendered path (`fit`, which needs its bounds).
Camera particleCamera(const scene::RenderSettings& render, const Vec2& particle,
                      const std::optional<PathBounds>& fitBounds, const PixelRect& viewport);

// Everything the particle view shows at one instant, in world coordinates:
// grid, trail, body, long axis n, velocity arrow, the external force, and the
// labels (title, time, parameters). A pure function: no GL, no I/O.
struct ParticleViewInput {
  const simulation::Sample& now;
  const Trail& trail;
  const scene::Scene& scene;
  std::optional<PathBounds> fitBounds;
};
Frame describeParticleFrame(const ParticleViewInput& input);
// The same into a part of a larger frame (render.layout = "both").
void appendParticleView(const ParticleViewInput& input, const PixelRect& rect, Frame& frame);

// The pieces, for tests and for other layouts.
View particleView(const ParticleViewInput& input, const PixelRect& viewport);
// Line widths and text sizes scale with the image (1280x720 = 1), by its
// smaller ratio so that labels fit a narrow image too.
double uiScale(const scene::RenderSettings& render);
// "γ = 3    κ = 0.2    g = 1.2" (and a, b where not the paper's, the equations
// where not the full model).
std::string parameterLine(const scene::Scene& scene);

}  // namespace spp::frame
