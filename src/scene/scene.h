#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "frame/animation_frame.h"
#include "frame/particle_view.h"
#include "frame/phase_portrait.h"
#include "render/antialias.h"
#include "scene/figure_length.h"
#include "scene/input_error.h"
#include "simulation/initial_box.h"
#include "simulation/run_spec.h"

namespace spp::scene {

// [render]: how `spp render` turns the run into frames.
struct RenderSettings {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double speed = 4.0;  // simulated time units per second of video
  render::Antialias antialias = render::Antialias::kAnalytic;
  frame::ParticleStyle particle;  // camera, body, arrow, trail, grid, labels
  int pngLevel = 1;               // zlib level 0-9: 1 is fast and, on flat colours, small
  frame::Layout layout = frame::Layout::kParticle;  // the particle, its portrait, or both
};

// [portrait]: the phi-psi figure of `spp portrait` and of render.layout.
struct PortraitSettings {
  // Extra initial states, each drawn as its own attractor (the scene's
  // [initial] is always the first): coexisting attractors side by side.
  std::vector<simulation::InitialState> initial;
  frame::PortraitElements elements;  // direction field, nullclines, fixed points
  // The figure of `spp portrait`; unset: the journal's column (its page
  // for several panels) and a height in proportion.
  std::optional<FigureLength> width;
  std::optional<FigureLength> height;
};

// [basins]: the initial states `spp basins` draws and classifies.
struct BasinSettings {
  std::int64_t samples = 64;
  std::int64_t seed = 1;
  simulation::InitialBox box;
};

// A validated scene: every value present, in range, with its defaults filled.
struct Scene {
  std::string path;
  std::string title;
  simulation::RunSpec run;
  RenderSettings render;
  PortraitSettings portrait;
  BasinSettings basins;
  // Where each key given stands (a file position or a --set).
  KeyLocations locations;

  // The title, or the file's path where it has none.
  const std::string& displayTitle() const { return title.empty() ? path : title; }
  // Where a dotted key was given; the file itself for a default.
  SourceLocation where(std::string_view key) const {
    const auto it = locations.find(key);
    return it != locations.end() ? it->second : SourceLocation{.origin = path};
  }
  // Of several keys that together make a value too large, the first one the
  // scene gives (the first one named where it gives none): the one to blame.
  std::string blame(std::initializer_list<std::string_view> keys) const {
    for (const std::string_view key : keys) {
      if (locations.count(key)) return std::string(key);
    }
    return std::string(*keys.begin());
  }
};

}  // namespace spp::scene
