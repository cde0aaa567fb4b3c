#include "pipeline/render_run.h"

#include <malloc.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "analysis/phase_fixed_points.h"
#include "frame/palette.h"
#include "frame/particle_view.h"
#include "frame/phase_portrait.h"
#include "frame/text_format.h"
#include "frame/trail.h"
#include "model/reduced_model.h"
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

// What the frames need of the whole run before the first is drawn: the path's
// bounds for the `fit` camera and, for a portrait layout, the phi-psi path of
// every sample. Also the dry run that finds a blow-up before any file is written.
struct Prepass {
  frame::PathBounds bounds;
  std::vector<frame::Vec2> phasePath;  // (phi, psi) of sample j, every sample
};

Prepass prepass(const scene::Scene& scene, const FrameTiming& timing) {
  Prepass out;
  const bool portrait = scene.render.layout != scene::Layout::kParticle;
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    if (j++ >= timing.leadIn) out.bounds.add(positionOf(s));
    if (portrait) out.phasePath.emplace_back(s.polar.phi, s.polar.psi);
  };
  simulation::run(scene, timing.clock(), callbacks);
  return out;
}

// The phi-psi plot of an animation: the attractor over the rendered window,
// faint; the last render.trail time units of it, bold; the state now.
frame::PhasePortrait livePortrait(const frame::PhasePortrait& still, const Prepass& pre,
                                  const FrameTiming& timing, std::int64_t j, double trail) {
  frame::PhasePortrait p = still;
  frame::PhaseCurve faint;
  faint.points.assign(pre.phasePath.begin() + timing.leadIn, pre.phasePath.end());
  faint.color = frame::curveColor(0).withAlpha(0.25f);
  faint.widthPx = 1.5;
  p.curves.push_back(std::move(faint));
  const auto recent = static_cast<std::int64_t>(std::ceil(trail / timing.sampleEvery()));
  frame::PhaseCurve bold;
  bold.points.assign(pre.phasePath.begin() + std::max<std::int64_t>(0, j - recent),
                     pre.phasePath.begin() + j + 1);
  bold.color = frame::curveColor(0);
  bold.widthPx = 2.5;
  p.curves.push_back(std::move(bold));
  p.current = pre.phasePath[static_cast<std::size_t>(j)];
  return p;
}

void makeDirectory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw output::IoError("cannot create the folder " + directory + ": " + error.message());
}

// Frames a longer earlier run left in the folder would pass for part of this one.
void removeStaleFrames(const std::string& directory, std::int64_t frames) {
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    // frame_NNNNN.png, five digits or more.
    const std::string file = entry.path().filename().string();
    if (!file.starts_with("frame_") || !file.ends_with(".png")) continue;
    const std::string digits = file.substr(6, file.size() - 10);
    if (digits.size() < 5 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::stoll(digits) >= frames) std::filesystem::remove(entry.path());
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
      {"layout", std::string(scene::toString(r.layout))},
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

frame::Frame describeFrame(const scene::Scene& scene, const frame::ParticleViewInput& in,
                           const frame::PhasePortrait& still, const Prepass& pre,
                           const FrameTiming& timing, std::int64_t j) {
  const scene::RenderSettings& r = scene.render;
  if (r.layout == scene::Layout::kParticle) return frame::describeParticleFrame(in);
  frame::Frame f;
  f.width = r.width;
  f.height = r.height;
  f.background = frame::palette::kBackground;
  const double w = r.width, h = r.height, u = frame::uiScale(r);
  const frame::PhasePortrait live = livePortrait(still, pre, timing, j, r.trail);
  if (r.layout == scene::Layout::kBoth) {
    frame::appendParticleView(in, {0, 0, 0.5 * w, h}, f);
    frame::describePhasePortrait(live, {0.5 * w, 0.0, 0.5 * w, h}, 0.8 * u, f);
  } else {
    frame::describePhasePortrait(live, {0, 0, w, h}, u, f);
    f.labels.push_back({"t = " + frame::formatFixed(in.now.t, 2),
                        {w - 16 * u, 30 * u},
                        18 * u,
                        frame::palette::kText,
                        frame::Anchor::kRight});
  }
  return f;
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
  const Prepass pre = prepass(scene, timing);
  std::optional<frame::PathBounds> fit;
  if (r.camera == scene::CameraMode::kFit) fit = pre.bounds;
  frame::PhasePortrait still;
  if (r.layout != scene::Layout::kParticle) {
    const model::ReducedModel reduced(scene.parameters);
    still.title = "φ-ψ plane";
    still.subtitle = "fixed points of the reduced equations: ■ stable, ○ unstable, × saddle";
    if (scene.portrait.fixedPoints) still.fixedPoints = analysis::findPhaseFixedPoints(reduced);
    still.flow = [reduced](double phi, double psi) { return reduced.flow(phi, psi); };
    still.directionField = scene.portrait.directionField;
    still.nullclines = scene.portrait.nullclines;
  }

  makeDirectory(directory);
  // An old run.json would vouch for a folder this run is rewriting.
  std::filesystem::remove(directory + "/run.json");
  render::Renderer renderer(r.width, r.height, r.antialias);
  output::FrameSequenceWriter writer(directory, r.width, r.height, r.pngLevel);
  std::optional<output::VideoWriter> video;
  if (!videoPath.empty()) video.emplace(videoPath, r.width, r.height, r.fps);
  // The trail never holds more than the run samples.
  frame::Trail trail(std::min(r.trail, simulation::endTime(scene)), timing.sampleEvery());
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    trail.push(s.t, positionOf(s));
    const std::int64_t k = timing.frameOfSample(j++);
    if (k < 0) return;
    const frame::Frame f = describeFrame(scene, {s, trail, scene, fit}, still, pre, timing, j - 1);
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
