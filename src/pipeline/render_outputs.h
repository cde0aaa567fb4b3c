#pragma once

#include <string>

#include "pipeline/render_run.h"
#include "scene/scene.h"

namespace spp::pipeline {

// Where `spp render` puts a run.
struct RenderOutputs {
  std::string directory;  // frame_00000.png ... and run.json
  std::string videoPath;  // also an H.264 video through ffmpeg, where not empty
};

// `spp render`: the scene's frames into the folder (and the video), then
// run.json. Nothing is made before the scene's frame count is checked.
RenderReport renderToOutputs(const scene::Scene& scene, const RenderOutputs& outputs,
                             const FrameProgress& onFrame);

}  // namespace spp::pipeline
