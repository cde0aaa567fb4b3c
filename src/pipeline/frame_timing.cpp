#include "pipeline/frame_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene/input_error.h"
#include "scene/limits.h"

namespace spp::pipeline {
namespace {
// The trail's sampling: fine enough that a turn of radius ~1 looks round.
constexpr double kMaxTrailSpacing = 0.05;
}  // namespace

FrameTiming FrameTiming::of(const scene::Scene& scene) {
  FrameTiming t;
  const scene::RenderSettings& r = scene.render;
  t.frameInterval = r.speed / r.fps;
  const simulation::TimeSettings& time = scene.run.time;
  const double frames = std::floor(time.duration / t.frameInterval * (1 + 1e-12) + 1e-9) + 1;
  if (!(frames <= scene::kMaxFrames)) {
    const std::string key = scene.blame({"time.duration", "render.fps", "render.speed"});
    throw scene::InputError(scene.where(key), key,
                            "time.duration, render.fps and render.speed give " +
                                scene::formatCount(frames) + " frames, more than " +
                                scene::formatCount(scene::kMaxFrames));
  }
  t.frames = static_cast<std::int64_t>(frames);
  // Every count below is checked in floating point before it is cast.
  const double substeps = std::max(1.0, std::ceil(t.frameInterval / kMaxTrailSpacing - 1e-9));
  const double every = t.frameInterval / substeps;
  const double trailSamples = std::min(time.transient + time.duration, r.particle.trail) / every;
  if (!(substeps * frames <= scene::kMaxStoredSamples)) {
    const std::string key = scene.blame({"render.fps", "render.speed", "time.duration"});
    throw scene::InputError(scene.where(key), key,
                            "the frames sample the path " + scene::formatCount(substeps * frames) +
                                " times (every 0.05 time units at most), more than " +
                                scene::formatCount(scene::kMaxStoredSamples));
  }
  if (!(trailSamples <= scene::kMaxStoredSamples)) {
    throw scene::InputError(scene.where("render.trail"), "render.trail",
                            "holds " + scene::formatCount(trailSamples) +
                                " samples at this frame rate, more than " +
                                scene::formatCount(scene::kMaxStoredSamples));
  }
  t.substeps = static_cast<int>(substeps);
  if (frame::showsPortrait(r.layout)) {
    // The portrait layouts keep the phi-psi path of every sample.
    const double samples = trailSamples + (frames - 1) * substeps;
    if (!(samples <= scene::kMaxStoredSamples)) {
      throw scene::InputError(scene.where("render.layout"), "render.layout",
                              "keeps the path of " + scene::formatCount(samples) +
                                  " samples for this duration, more than " +
                                  scene::formatCount(scene::kMaxStoredSamples));
    }
  }
  t.leadIn = static_cast<std::int64_t>(
      std::floor(std::min(time.transient, r.particle.trail) / every + 1e-9));
  t.first = time.transient - static_cast<double>(t.leadIn) * every;
  return t;
}

integrate::SampleClock FrameTiming::clock() const {
  const double every = sampleEvery();
  const std::int64_t samples = leadIn + (frames - 1) * substeps;
  return integrate::SampleClock(first, every, first + static_cast<double>(samples) * every);
}

}  // namespace spp::pipeline
