#include "pipeline/render_run.h"

#include <cmath>
#include <optional>

#include "frame/animation_frame.h"
#include "frame/trail.h"
#include "pipeline/description_sink.h"
#include "pipeline/frame_timing.h"
#include "render/renderer.h"
#include "simulation/run.h"
#include "util/elapsed.h"
#include "util/stop.h"

namespace spp::pipeline {
namespace {

using util::secondsSince;
using util::SteadyClock;

frame::Vec2 positionOf(const simulation::Sample& s) { return {s.x, s.y}; }

// The trail the frames draw: what of the run it holds before a frame is
// drawn fixes where a loop taken up at a checkpoint has to begin.
frame::Trail trailFor(const scene::Scene& scene, const FrameTiming& timing) {
  // The trail never holds more than the run samples.
  return frame::Trail(std::min(scene.render.particle.trail, simulation::endTime(scene.run)),
                      timing.sampleEvery());
}

// Collects the prepass from every sample of a run from t = 0.
simulation::RunCallbacks prepassCallbacks(const scene::Scene& scene, const FrameTiming& timing,
                                          Prepass& out, std::int64_t& j) {
  const bool portrait = frame::showsPortrait(scene.render.layout);
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&out, &j, &timing, portrait](const simulation::Sample& s) {
    if (j++ >= timing.leadIn) out.bounds.add(positionOf(s));
    if (portrait) out.phasePath.emplace_back(s.polar.phi, s.polar.psi);
  };
  return callbacks;
}

Prepass prepass(const scene::Scene& scene, const FrameTiming& timing, const TimeProgress& onTime) {
  Prepass out;
  std::int64_t j = 0;
  simulation::RunCallbacks callbacks = prepassCallbacks(scene, timing, out, j);
  const double end = simulation::endTime(scene.run);
  if (onTime) callbacks.onProgress = [&](double t) { onTime(t, end); };
  simulation::run(scene.run, timing.clock(), callbacks);
  return out;
}

void discardAll(const std::vector<output::FrameSink*>& sinks) {
  for (output::FrameSink* sink : sinks) sink->discard();
}

}  // namespace

bool needsPrepass(const scene::Scene& scene) {
  return scene.render.particle.camera == frame::CameraMode::kFit ||
         frame::showsPortrait(scene.render.layout);
}

SharedPass sharedPass(
    const scene::Scene& scene, const std::vector<std::int64_t>& firstFrames,
    const std::function<void(std::size_t, const simulation::Checkpoint&)>& onCheckpoint,
    const TimeProgress& onTime) {
  const auto start = SteadyClock::now();
  const FrameTiming timing = FrameTiming::of(scene);
  SharedPass out;
  const bool whole = needsPrepass(scene);
  if (!whole && firstFrames.empty()) return out;
  // A frame's trail holds at most the trail's capacity of samples, all
  // pushed since: a loop that begins that many samples before the frame
  // draws it whole.
  const auto capacity = static_cast<std::int64_t>(trailFor(scene, timing).capacity());
  simulation::CheckpointRequest request;
  for (const std::int64_t k : firstFrames) {
    const std::int64_t sample = timing.leadIn + k * timing.substeps;
    request.beforeSamples.push_back(std::max<std::int64_t>(0, sample - capacity));
  }
  const std::size_t asked = firstFrames.size();
  request.onCheckpoint = [&out, &onCheckpoint, whole, asked](std::size_t i,
                                                             const simulation::Checkpoint& c) {
    out.checkpoints.push_back(c);
    if (onCheckpoint) onCheckpoint(i, c);
    return whole || i + 1 < asked;
  };
  std::int64_t j = 0;
  Prepass pre;
  simulation::RunCallbacks callbacks;
  if (whole) callbacks = prepassCallbacks(scene, timing, pre, j);
  const integrate::SampleClock clock = timing.clock();
  const double until =
      whole ? simulation::endTime(scene.run) : clock.time(request.beforeSamples.back());
  if (onTime) callbacks.onProgress = [&](double t) { onTime(t, until); };
  simulation::run(scene.run, clock, callbacks, request);
  if (whole) out.prepass = std::move(pre);
  out.seconds = secondsSince(start);
  return out;
}

RenderReport renderScene(const scene::Scene& scene, const std::vector<output::FrameSink*>& sinks,
                         const FrameProgress& onFrame, const TimeProgress& onTime,
                         const RenderFrom& from) {
  const auto start = SteadyClock::now();
  const FrameTiming timing = FrameTiming::of(scene);
  const scene::RenderSettings& r = scene.render;
  RenderReport report;
  try {
    std::optional<Prepass> made;
    const Prepass* pre = nullptr;
    if (needsPrepass(scene) && from.prepass) {
      pre = from.prepass;
      report.prepassSeconds = from.prepassSeconds;
    } else if (needsPrepass(scene)) {
      made = prepass(scene, timing, onTime);
      pre = &*made;
      report.prepassSeconds = secondsSince(start);
    }
    std::optional<frame::PathBounds> fit;
    if (r.particle.camera == frame::CameraMode::kFit) fit = pre->bounds;
    frame::PhasePortrait still;
    if (frame::showsPortrait(r.layout))
      still = frame::animationPortrait(scene.run.parameters, scene.portrait.elements);
    const frame::RunCaption caption{.title = scene.displayTitle(),
                                    .parameters = scene.run.parameters,
                                    .equations = scene.run.equations};
    const auto recent =
        static_cast<std::size_t>(std::ceil(r.particle.trail / timing.sampleEvery()));

    render::Renderer renderer(r.width, r.height, r.antialias);
    report.renderer = renderer.description();
    frame::Trail trail = trailFor(scene, timing);
    for (output::FrameSink* sink : sinks) sink->begin(timing.frames);
    std::vector<DescriptionSink*> describers;
    for (output::FrameSink* sink : sinks) {
      if (auto* d = dynamic_cast<DescriptionSink*>(sink)) describers.push_back(d);
    }
    bool drawing = false;  // past the transient
    // Samples count from t = 0 also where the loop is taken up later.
    std::int64_t j = from.checkpoint ? from.checkpoint->sample : 0;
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
      const frame::ParticleViewInput in{.now = s,
                                        .trail = trail,
                                        .style = r.particle,
                                        .caption = caption,
                                        .frameWidth = r.width,
                                        .frameHeight = r.height,
                                        .fitBounds = fit};
      std::optional<frame::PhasePortrait> live;
      if (pre && frame::showsPortrait(r.layout)) {
        live = frame::livePortrait(still, pre->phasePath, static_cast<std::size_t>(timing.leadIn),
                                   static_cast<std::size_t>(j - 1), recent);
      }
      const frame::Frame f = frame::describeAnimationFrame(r.layout, in, live ? &*live : nullptr);
      for (DescriptionSink* sink : describers) {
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
    if (from.checkpoint) {
      simulation::run(scene.run, timing.clock(), callbacks, *from.checkpoint);
    } else {
      simulation::run(scene.run, timing.clock(), callbacks);
    }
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
