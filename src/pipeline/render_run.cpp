#include "pipeline/render_run.h"

#include <malloc.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <regex>
#include <sstream>

#include "frame/particle_view.h"
#include "frame/trail.h"
#include "output/atomic_file.h"
#include "output/frame_sequence.h"
#include "output/io_error.h"
#include "output/video_writer.h"
#include "pipeline/frame_timing.h"
#include "render/renderer.h"
#include "simulation/run.h"

namespace spp::pipeline {
namespace {

frame::Vec2 positionOf(const simulation::Sample& s) { return {s.x, s.y}; }

// The path the frames show, for the `fit` camera; also the dry run that finds a
// blow-up before any file is written.
frame::PathBounds prepass(const scene::Scene& scene, const FrameTiming& timing) {
  frame::PathBounds bounds;
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    if (j++ >= timing.leadIn) bounds.add(positionOf(s));
  };
  simulation::run(scene, timing.clock(), callbacks);
  return bounds;
}

void makeDirectory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw output::IoError("cannot create the folder " + directory + ": " + error.message());
}

// Frames a longer earlier run left in the folder would pass for part of this one.
void removeStaleFrames(const std::string& directory, std::int64_t frames) {
  static const std::regex name(R"(frame_(\d{5,})\.png)");
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, m, name) && std::stoll(m[1].str()) >= frames) {
      std::filesystem::remove(entry.path());
    }
  }
}

void writeReport(const scene::Scene& scene, const std::string& directory, const FrameTiming& timing,
                 const RenderReport& report) {
  const model::Parameters& p = scene.parameters;
  const scene::RenderSettings& r = scene.render;
  toml::table json{
      {"spp_version", SPP_VERSION},
      {"scene_file", scene.path},
      {"scene", scene.document},
      {"title", scene.title},
      {"equations", std::string(scene::toString(scene.equations))},
      {"parameters",
       toml::table{
           {"gamma", p.gamma}, {"kappa", p.kappa}, {"a", p.a}, {"b", p.b}, {"g", p.g}, {"h", p.h}}},
      {"frames", report.frames},
      {"frame_pattern", "frame_%05d.png"},
      {"width", r.width},
      {"height", r.height},
      {"fps", r.fps},
      {"speed", r.speed},
      {"frame_interval", timing.frameInterval},
      {"first_frame_time", scene.time.transient},
      {"last_frame_time",
       scene.time.transient + static_cast<double>(report.frames - 1) * timing.frameInterval},
      {"antialias", std::string(scene::toString(r.antialias))},
      {"camera", std::string(scene::toString(r.camera))},
      {"renderer", report.renderer},
      {"timing",
       toml::table{{"seconds", report.seconds}, {"frames_per_second", report.framesPerSecond}}},
  };
  output::AtomicFile file(directory + "/run.json");
  std::ostringstream text;
  text << toml::json_formatter{json} << "\n";
  const std::string s = text.str();
  std::fwrite(s.data(), 1, s.size(), file.handle());
  file.commit();
}

}  // namespace

RenderReport renderScene(const scene::Scene& scene, const std::string& directory,
                         const std::function<void(std::int64_t, std::int64_t)>& onFrame,
                         const std::string& videoPath) {
  // glibc hands freed heap back to the OS after each frame and llvmpipe faults
  // it in again: keeping it made rendering about 3x faster here.
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const auto start = std::chrono::steady_clock::now();
  const FrameTiming timing = FrameTiming::of(scene);
  const scene::RenderSettings& r = scene.render;
  std::optional<frame::PathBounds> fit;
  {
    const frame::PathBounds bounds = prepass(scene, timing);
    if (r.camera == scene::CameraMode::kFit) fit = bounds;
  }

  makeDirectory(directory);
  render::Renderer renderer(r.width, r.height, r.antialias);
  output::FrameSequenceWriter writer(directory, r.width, r.height, r.pngLevel);
  std::optional<output::VideoWriter> video;
  if (!videoPath.empty()) video.emplace(videoPath, r.width, r.height, r.fps);
  frame::Trail trail(r.trail, timing.sampleEvery());
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    trail.push(s.t, positionOf(s));
    const std::int64_t k = timing.frameOfSample(j++);
    if (k < 0) return;
    const frame::Frame f = frame::describeParticleFrame({s, trail, scene, fit});
    const std::vector<std::uint8_t>& pixels = renderer.draw(f);
    writer.submit(k, pixels);
    if (video) video->write(pixels);
    if (onFrame) onFrame(k + 1, timing.frames);
  };
  simulation::run(scene, timing.clock(), callbacks);
  writer.finish();
  if (video) video->finish();
  removeStaleFrames(directory, timing.frames);

  RenderReport report;
  report.frames = timing.frames;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.framesPerSecond = static_cast<double>(report.frames) / report.seconds;
  report.renderer = renderer.description();
  writeReport(scene, directory, timing, report);
  return report;
}

}  // namespace spp::pipeline
