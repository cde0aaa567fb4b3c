#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/render_run.h"
#include "pipeline/run_folder.h"
#include "scene/scene.h"

namespace spp::pipeline {

// Where `spp render` puts a run.
struct RenderOutputs {
  std::string directory;   // frame_00000.png ..., scene.toml and run.json; empty: no frames
  std::string videoPath;   // also a video through ffmpeg (MP4, WebM or GIF by extension)
  std::string stillPath;   // instead: the first frame alone, as this PNG
  std::optional<int> crf;  // the video's constant-quality factor; none: the format's default
  FolderPolicy policy = FolderPolicy::kRefuseOthers;
  std::string commandLine;  // for run.json
  // Where the frames go, given the sinks made above: for a render shared by
  // several processes (src/distributed), which draws only its part and, at
  // the end, waits for the others' before run.json. Empty: those sinks.
  std::function<std::vector<output::FrameSink*>(const std::vector<output::FrameSink*>&)> wrapSinks;
  // Where the render loop starts, asked once `started` has returned: for a
  // shared render, whose one pass over the run (sharedPass, made when the
  // folder is planned) gives its checkpoint and prepass. Empty: from t = 0.
  std::function<RenderFrom()> from;
};

// What a render found in its folder and did with it.
struct RenderStart {
  std::int64_t resumedAt = 0;  // frames kept from an interrupted run
  int staleTemporaries = 0;    // left by a killed process, removed
  // The folder held this complete run (scene, settings, every frame): no
  // frame is drawn, and the video, if asked for, is made from its frames.
  bool reused = false;
};

// `spp render`: the scene's frames into the folder (and the video), then
// run.json, the mark of a complete run. Before any work: the frame count is
// checked, the folder is inspected (another scene's run or an interrupted one
// is refused, as the policy says: OutputConflict), temporary files of a killed
// process are removed, and the video's path is checked. `started` is told
// what was found before the first frame. A folder that holds this run
// complete is left as it is (unless kForce): RenderStart::reused.
RenderReport renderToOutputs(const scene::Scene& scene, const RenderOutputs& outputs,
                             const FrameProgress& onFrame,
                             const std::function<void(const RenderStart&)>& started = {},
                             const TimeProgress& onTime = {});

}  // namespace spp::pipeline
