#pragma once

#include <string>

#include "pipeline/frame_timing.h"
#include "pipeline/render_run.h"
#include "scene/scene.h"

namespace spp::pipeline {

// DIR/run.json: the scene as read (after --set), the parameters, the frames
// and their times, the renderer and the timing. Written atomically.
void writeRunReport(const scene::Scene& scene, const std::string& directory,
                    const FrameTiming& timing, const RenderReport& report);

}  // namespace spp::pipeline
