#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "output/frame_sink.h"
#include "scene/scene.h"

namespace spp::pipeline {

struct RenderReport {
  std::int64_t frames = 0;
  double seconds = 0;  // the whole run: simulation, drawing, encoding
  // Of it, the pass that simulates the run once before the first frame where
  // the frames need the whole path (the fit camera, the portrait layouts);
  // 0 where there was none.
  double prepassSeconds = 0;
  double framesPerSecond = 0;
  std::int64_t resumedAt = 0;  // frames kept from an interrupted run
  std::string renderer;        // GL version and renderer
};

// Called after each frame with (frames done, frames in all).
using FrameProgress = std::function<void(std::int64_t done, std::int64_t total)>;
// Called while no frame is drawn yet (the transient, the first pass) with the
// time reached and the time it runs to.
using TimeProgress = std::function<void(double t, double until)>;

// Simulates the scene, draws every frame of its layout and hands each, in
// order, to every sink; finishes them at the end. A numerical blow-up
// (SimulationFailure) makes every sink discard what it wrote. Throws
// InputError, SimulationFailure, RenderError or IoError.
RenderReport renderScene(const scene::Scene& scene, const std::vector<output::FrameSink*>& sinks,
                         const FrameProgress& onFrame, const TimeProgress& onTime = {});

}  // namespace spp::pipeline
