#include "pipeline/render_outputs.h"

#include <filesystem>
#include <memory>
#include <optional>

#include "output/frame_sequence.h"
#include "output/video_writer.h"
#include "pipeline/frame_timing.h"
#include "pipeline/run_report.h"

namespace spp::pipeline {

RenderReport renderToOutputs(const scene::Scene& scene, const RenderOutputs& outputs,
                             const FrameProgress& onFrame) {
  const FrameTiming timing = FrameTiming::of(scene);  // refuses a mistyped duration first
  const scene::RenderSettings& r = scene.render;
  output::FrameSequenceWriter frames(outputs.directory, r.width, r.height, r.pngLevel);
  // An old run.json would vouch for a folder this run is rewriting.
  std::filesystem::remove(outputs.directory + "/run.json");
  std::vector<output::FrameSink*> sinks = {&frames};
  std::optional<output::VideoWriter> video;
  if (!outputs.videoPath.empty()) {
    video.emplace(outputs.videoPath, r.width, r.height, r.fps);
    sinks.push_back(&*video);
  }
  const RenderReport report = renderScene(scene, sinks, onFrame);
  writeRunReport(scene, outputs.directory, timing, report);
  return report;
}

}  // namespace spp::pipeline
