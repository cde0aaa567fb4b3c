#include "pipeline/render_run.h"

#include <malloc.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "frame/animation_frame.h"
#include "frame/trail.h"
#include "pipeline/frame_timing.h"
#include "render/renderer.h"
#include "simulation/run.h"
#include "util/stop.h"

namespace spp::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

frame::Vec2 positionOf(const simulation::Sample& s) { return {s.x, s.y}; }

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// What the frames need of the whole run before the first is drawn: the path's
// bounds for the `fit` camera and, for a portrait layout, the phi-psi path of
// every sample.
struct Prepass {
  frame::PathBounds bounds;
  std::vector<frame::Vec2> phasePath;  // (phi, psi) of sample j, every sample
};

bool needsPrepass(const scene::Scene& scene) {
  return scene.render.particle.camera == frame::CameraMode::kFit ||
         frame::showsPortrait(scene.render.layout);
}

Prepass prepass(const scene::Scene& scene, const FrameTiming& timing, const TimeProgress& onTime) {
  Prepass out;
  const bool portrait = frame::showsPortrait(scene.render.layout);
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) {
    if (j++ >= timing.leadIn) out.bounds.add(positionOf(s));
    if (portrait) out.phasePath.emplace_back(s.polar.phi, s.polar.psi);
  };
  const double end = simulation::endTime(scene.run);
  if (onTime) callbacks.onProgress = [&](double t) { onTime(t, end); };
  simulation::run(scene.run, timing.clock(), callbacks);
  return out;
}

void discardAll(const std::vector<output::FrameSink*>& sinks) {
  for (output::FrameSink* sink : sinks) sink->discard();
}

}  // namespace

RenderReport renderScene(const scene::Scene& scene, const std::vector<output::FrameSink*>& sinks,
                         const FrameProgress& onFrame, const TimeProgress& onTime) {
  // glibc hands freed heap back to the OS after each frame and llvmpipe faults
  // it in again: keeping it made rendering about 3x faster here.
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const auto start = Clock::now();
  const FrameTiming timing = FrameTiming::of(scene);
  const scene::RenderSettings& r = scene.render;
  RenderReport report;
  try {
    std::optional<Prepass> pre;
    if (needsPrepass(scene)) {
      pre = prepass(scene, timing, onTime);
      report.prepassSeconds = secondsSince(start);
    }
    std::optional<frame::PathBounds> fit;
    if (r.particle.camera == frame::CameraMode::kFit) fit = pre->bounds;
    frame::PhasePortrait still;
    if (frame::showsPortrait(r.layout))
      still = frame::animationPortrait(scene.run.parameters, scene.portrait.elements);
    const frame::RunCaption caption{scene.displayTitle(), scene.run.parameters,
                                    scene.run.equations};
    const auto recent =
        static_cast<std::size_t>(std::ceil(r.particle.trail / timing.sampleEvery()));

    render::Renderer renderer(r.width, r.height, r.antialias);
    report.renderer = renderer.description();
    // The trail never holds more than the run samples.
    frame::Trail trail(std::min(r.particle.trail, simulation::endTime(scene.run)),
                       timing.sampleEvery());
    for (output::FrameSink* sink : sinks) sink->begin(timing.frames);
    bool drawing = false;  // past the transient
    std::int64_t j = 0;
    simulation::RunCallbacks callbacks;
    callbacks.onSample = [&](const simulation::Sample& s) {
      trail.push(s.t, positionOf(s));
      const std::int64_t k = timing.frameOfSample(j++);
      if (k < 0) return;
      drawing = true;
      util::throwIfStopped();
      // A resumed run draws only the frames some sink still takes.
      bool wanted = false;
      for (const output::FrameSink* sink : sinks) wanted = wanted || sink->wants(k);
      if (!wanted) {
        if (onFrame) onFrame(k + 1, timing.frames);
        return;
      }
      const frame::ParticleViewInput in{s, trail, r.particle, caption, r.width, r.height, fit};
      std::optional<frame::PhasePortrait> live;
      if (pre && frame::showsPortrait(r.layout)) {
        live = frame::livePortrait(still, pre->phasePath, static_cast<std::size_t>(timing.leadIn),
                                   static_cast<std::size_t>(j - 1), recent);
      }
      const frame::Frame f = frame::describeAnimationFrame(r.layout, in, live ? &*live : nullptr);
      for (output::FrameSink* sink : sinks) {
        if (sink->wants(k)) sink->describe(k, f);
      }
      const std::vector<std::uint8_t>& pixels = renderer.draw(f);
      for (output::FrameSink* sink : sinks) {
        if (sink->wants(k)) sink->write(k, pixels);
      }
      if (onFrame) onFrame(k + 1, timing.frames);
    };
    if (onTime) {
      callbacks.onProgress = [&](double t) {
        if (!drawing && t < scene.run.time.transient) onTime(t, scene.run.time.transient);
      };
    }
    simulation::run(scene.run, timing.clock(), callbacks);
  } catch (const simulation::SimulationFailure&) {
    discardAll(sinks);
    throw;
  }
  for (output::FrameSink* sink : sinks) sink->finish();

  report.frames = timing.frames;
  report.seconds = secondsSince(start);
  report.framesPerSecond = static_cast<double>(report.frames) / report.seconds;
  return report;
}

}  // namespace spp::pipeline
