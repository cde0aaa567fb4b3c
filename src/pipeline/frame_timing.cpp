#include "pipeline/frame_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene/input_error.h"

namespace spp::pipeline {
namespace {
// The trail's sampling: fine enough that a turn of radius ~1 looks round.
constexpr double kMaxTrailSpacing = 0.05;
// Ten million frames is over three days of video at 30 fps: beyond it a value
// is mistyped.
constexpr double kMaxFrames = 1e7;

std::string formatCount(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}
}  // namespace

FrameTiming FrameTiming::of(const scene::Scene& scene) {
  FrameTiming t;
  const scene::RenderSettings& r = scene.render;
  t.frameInterval = r.speed / r.fps;
  const simulation::TimeSettings& time = scene.run.time;
  const double frames = std::floor(time.duration / t.frameInterval * (1 + 1e-12) + 1e-9) + 1;
  if (!(frames <= kMaxFrames)) {
    throw scene::InputError(scene::SourceLocation{scene.path, 0, 0}, "time.duration",
                            "with render.fps and render.speed gives " + formatCount(frames) +
                                " frames, more than " + formatCount(kMaxFrames));
  }
  t.frames = static_cast<std::int64_t>(frames);
  t.substeps = std::max(1, static_cast<int>(std::ceil(t.frameInterval / kMaxTrailSpacing - 1e-9)));
  const double every = t.sampleEvery();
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
