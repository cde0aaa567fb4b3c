#include "pipeline/render_outputs.h"

#include <filesystem>
#include <optional>

#include "output/atomic_file.h"
#include "output/frame_sequence.h"
#include "output/io_error.h"
#include "output/output_paths.h"
#include "output/still_image.h"
#include "output/video_writer.h"
#include "pipeline/frame_timing.h"
#include "pipeline/frames_video.h"
#include "pipeline/run_report.h"
#include "pipeline/vector_still.h"
#include "render/vector_format.h"
#include "scene/resolved_scene.h"

namespace spp::pipeline {
namespace {

namespace fs = std::filesystem;

// scene.toml's text: the run's scene, resolved.
std::string sceneFile(const std::string& sceneToml) {
  return "# The scene of the run in this folder, every value resolved: spp render on this file\n"
         "# (or on the run.json beside it) renders the same frames.\n" +
         sceneToml;
}

// The incomplete mark's text: a scene file of the run, with a line that says why it is there.
std::string markText(const std::string& sceneToml) {
  return "# An incomplete spp render of this scene: continue with spp render --resume.\n" +
         sceneToml;
}

void writeText(const std::string& path, const std::string& text) {
  output::AtomicFile file(path);
  std::fwrite(text.data(), 1, text.size(), file.handle());
  file.commit();
}

// Whether the folder's complete run is of this scene: by value where the
// folder has its scene.toml, by run.json's scene where an older spp left none.
bool completeRunIsThis(const RunFolder& folder, const std::string& sceneToml,
                       const std::string& sceneJson) {
  if (!folder.completeSceneToml.empty())
    return sameResolvedScene(folder.completeSceneToml, sceneToml);
  return folder.completeScene == sceneJson;
}

// Whether the folder holds this very run, whole: its frames need not be
// drawn again (by the scene and the frame files, not their pixels: --force
// draws them).
bool holdsThisRun(const RunFolder& folder, const std::string& sceneToml,
                  const std::string& sceneJson, std::int64_t frames) {
  return folder.complete && !folder.interrupted && folder.firstMissingFrame >= frames &&
         completeRunIsThis(folder, sceneToml, sceneJson);
}

// What the folder allows, by the policy: the frame to resume at (0: all).
std::int64_t planFor(const RunFolder& folder, const std::string& sceneToml,
                     const std::string& sceneJson, FolderPolicy policy) {
  const std::string& dir = folder.path;
  if (policy == FolderPolicy::kForce) return 0;
  if (policy == FolderPolicy::kResume) {
    if (folder.complete && !folder.interrupted) {
      if (!completeRunIsThis(folder, sceneToml, sceneJson))
        throw output::OutputConflict(dir +
                                     " holds a complete run of another scene: nothing to "
                                     "resume (render again with --force)");
      return 0;  // complete, with frames missing: rendered again, to the same bytes
    }
    if (!folder.interrupted) {
      if (!folder.hasFrames) return 0;
      throw output::OutputConflict(dir +
                                   " holds frame_NNNNN.png files but no run of spp's (no "
                                   "run.json, no " +
                                   std::string(kIncompleteMark) +
                                   "): nothing to resume; start over in it with --force, or "
                                   "choose another -o");
    }
    if (!sameResolvedScene(folder.interruptedScene, sceneToml))
      throw output::OutputConflict(dir +
                                   " holds an interrupted run of another scene or settings "
                                   "(render again with --force)");
    return folder.firstMissingFrame;
  }
  if (folder.interrupted) {
    throw output::OutputConflict(dir +
                                 " holds an incomplete run: continue it with --resume (and the "
                                 "options it was started with) or start over with --force");
  }
  if (folder.hasFrames && !folder.complete) {
    throw output::OutputConflict(dir +
                                 " holds frame_NNNNN.png files but no run of spp's (no "
                                 "run.json, no " +
                                 std::string(kIncompleteMark) +
                                 "): start over in it with --force, or choose another -o");
  }
  if (folder.complete && !completeRunIsThis(folder, sceneToml, sceneJson)) {
    throw output::OutputConflict(dir +
                                 " holds a complete run of another scene (its run.json "
                                 "differs): replace it with --force, or choose another -o");
  }
  return 0;
}

}  // namespace

RenderReport renderToOutputs(const scene::Scene& scene, const RenderOutputs& outputs,
                             const FrameProgress& onFrame,
                             const std::function<void(const RenderStart&)>& started,
                             const TimeProgress& onTime) {
  const FrameTiming timing = FrameTiming::of(scene);  // refuses a mistyped duration first
  const scene::RenderSettings& r = scene.render;
  std::optional<output::VideoFormat> format;
  if (!outputs.videoPath.empty()) {
    format = output::videoFormatOf(outputs.videoPath);
    output::checkVideoTarget(outputs.videoPath);
  }
  if (!outputs.stillPath.empty()) {
    output::checkOutputFile(outputs.stillPath);
    if (started) started({});
    if (render::vectorFormatOf(outputs.stillPath)) {
      VectorStillWriter still(outputs.stillPath);
      return renderScene(scene, {&still}, onFrame, onTime);
    }
    output::StillImageWriter still(outputs.stillPath, r.width, r.height, r.pngLevel);
    return renderScene(scene, {&still}, onFrame, onTime);
  }
  const std::string sceneToml = scene::resolvedSceneToml(scene);
  const std::string sceneJson = scene::resolvedSceneJson(scene);
  const bool frames = !outputs.directory.empty();
  RenderStart start;
  std::optional<output::FrameSequenceWriter> sequence;
  std::error_code error;
  if (frames) {
    const RunFolder folder = RunFolder::inspect(outputs.directory);
    // (A render shared by several processes draws as it always did.)
    if (outputs.policy != FolderPolicy::kForce && !outputs.wrapSinks &&
        holdsThisRun(folder, sceneToml, sceneJson, timing.frames)) {
      start.reused = true;
      start.resumedAt = timing.frames;
      start.staleTemporaries = removeStaleTemporaries(outputs.directory);
      if (started) started(start);
      if (format)
        encodeVideoFromFrames(outputs.directory, timing.frames, outputs.videoPath, *format, r.width,
                              r.height, r.fps, outputs.crf);
      RenderReport report;
      report.frames = report.resumedAt = timing.frames;
      return report;
    }
    start.resumedAt =
        std::min(planFor(folder, sceneToml, sceneJson, outputs.policy), timing.frames);
    sequence.emplace(outputs.directory, r.width, r.height, r.pngLevel, start.resumedAt);
    start.staleTemporaries = removeStaleTemporaries(outputs.directory);
    if (outputs.policy == FolderPolicy::kForce) clearRun(outputs.directory);
    // From here until run.json the folder holds an incomplete run of this scene.
    fs::remove(fs::path(outputs.directory) / "run.json", error);
    writeText(outputs.directory + "/" + kIncompleteMark, markText(sceneToml));
  }
  std::vector<output::FrameSink*> sinks;
  if (sequence) sinks.push_back(&*sequence);
  std::optional<output::VideoWriter> video;
  if (format) {
    video.emplace(outputs.videoPath, *format, r.width, r.height, r.fps, outputs.crf);
    sinks.push_back(&*video);
  }
  if (outputs.wrapSinks) sinks = outputs.wrapSinks(sinks);
  RenderReport report;
  try {
    // (A shared render makes its first pass here, and may fail in it.)
    if (started) started(start);
    report =
        renderScene(scene, sinks, onFrame, onTime, outputs.from ? outputs.from() : RenderFrom{});
  } catch (const simulation::SimulationFailure&) {
    // The sinks removed their frames: nothing of this run is worth resuming.
    if (frames) {
      if (start.resumedAt == 0) fs::remove(fs::path(outputs.directory) / kIncompleteMark, error);
      if (fs::is_empty(outputs.directory, error)) fs::remove(outputs.directory, error);
    }
    throw;
  }
  report.resumedAt = start.resumedAt;
  if (frames) {
    // The scene, every value resolved, as a scene file beside the frames:
    // spp render DIR/run.json (or DIR/scene.toml) renders the same frames.
    writeText(outputs.directory + "/" + kRunScene, sceneFile(sceneToml));
    writeRunReport(scene, outputs.directory, timing, report, sceneJson, outputs.commandLine);
    fs::remove(fs::path(outputs.directory) / kIncompleteMark, error);
  }
  return report;
}

}  // namespace spp::pipeline
