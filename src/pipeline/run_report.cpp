#include "pipeline/run_report.h"

#include <cstdio>

#include "model/parameter_list.h"
#include "output/atomic_file.h"
#include "output/json_writer.h"

namespace spp::pipeline {

void writeRunReport(const scene::Scene& scene, const std::string& directory,
                    const FrameTiming& timing, const RenderReport& report,
                    const std::string& sceneJson, const std::string& commandLine) {
  const model::Parameters& p = scene.run.parameters;
  const scene::RenderSettings& r = scene.render;
  output::JsonObject parameters;
  for (const model::ParameterInfo& info : model::kModelParameters)
    parameters.field(info.key, info.of(p));
  output::JsonObject seconds;
  seconds.field("seconds", report.seconds)
      .field("prepass_seconds", report.prepassSeconds)
      .field("frames_per_second", report.framesPerSecond);

  output::JsonObject json = output::JsonObject::multiline();
  json.field("spp_version", SPP_VERSION)
      .field("command_line", commandLine)
      .field("scene_file", scene.path)
      .raw("scene", sceneJson)
      .field("title", scene.title)
      .field("equations", util::nameOf(simulation::kEquationNames, scene.run.equations))
      .raw("parameters", parameters.str())
      .field("frames", static_cast<long long>(report.frames))
      .field("frame_pattern", "frame_%05d.png")
      .field("width", r.width)
      .field("height", r.height)
      .field("fps", r.fps)
      .field("speed", r.speed)
      .field("frame_interval", timing.frameInterval)
      .field("first_frame_time", scene.run.time.transient)
      .field("last_frame_time", scene.run.time.transient +
                                    static_cast<double>(report.frames - 1) * timing.frameInterval)
      .field("antialias", util::nameOf(render::kAntialiasNames, r.antialias))
      .field("camera", util::nameOf(frame::kCameraNames, r.particle.camera))
      .field("layout", util::nameOf(frame::kLayoutNames, r.layout))
      .field("renderer", report.renderer)
      .field("resumed_at_frame", static_cast<long long>(report.resumedAt))
      .raw("timing", seconds.str());
  output::AtomicFile file(directory + "/run.json");
  const std::string text = json.str() + "\n";
  std::fwrite(text.data(), 1, text.size(), file.handle());
  file.commit();
}

}  // namespace spp::pipeline
