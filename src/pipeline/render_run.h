#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "scene/scene.h"

namespace spp::pipeline {

struct RenderReport {
  std::int64_t frames = 0;
  double seconds = 0;  // the whole run: simulation, drawing, PNG
  double framesPerSecond = 0;
  std::string renderer;  // GL version and renderer
};

// `spp render`: simulates the scene, draws every frame of the particle view
// and writes DIR/frame_00000.png ... and DIR/run.json. The whole run is
// simulated once before anything is written, so that a blow-up (exit 3) leaves
// no frames, and so that the `fit` camera knows the path. Throws InputError,
// SimulationFailure, RenderError or IoError.
// With `videoPath` set, the frames also go to an H.264 video through ffmpeg.
RenderReport renderScene(
    const scene::Scene& scene, const std::string& directory,
    const std::function<void(std::int64_t frame, std::int64_t frames)>& onFrame,
    const std::string& videoPath = "");

}  // namespace spp::pipeline
