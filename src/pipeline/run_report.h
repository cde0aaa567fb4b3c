#pragma once

#include <string>

#include "pipeline/frame_timing.h"
#include "pipeline/render_run.h"
#include "scene/scene.h"

namespace spp::pipeline {

// DIR/run.json, the mark of a complete run: every resolved scene value
// (`sceneJson`), the spp version and the command line, the frames and their
// times, the renderer and the timing. Written atomically, last.
void writeRunReport(const scene::Scene& scene, const std::string& directory,
                    const FrameTiming& timing, const RenderReport& report,
                    const std::string& sceneJson, const std::string& commandLine);

}  // namespace spp::pipeline
