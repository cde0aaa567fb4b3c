#pragma once

#include <cstdint>

#include "integrate/sample_clock.h"
#include "scene/scene.h"

namespace spp::pipeline {

// When frames fall and how densely the trail is sampled between them.
// Frame k shows t = transient + k * speed / fps, for t up to transient + duration;
// the trail is sampled `substeps` times a frame (at least every 0.05 time units,
// so that a curve stays smooth), starting up to render.trail before the first
// frame so that the first frame already has its trail.
struct FrameTiming {
  double frameInterval = 0;  // simulated time between frames
  std::int64_t frames = 0;
  int substeps = 1;
  std::int64_t leadIn = 0;  // samples before the first frame
  double first = 0;         // time of the first sample

  static FrameTiming of(const scene::Scene& scene);
  integrate::SampleClock clock() const;
  double sampleEvery() const { return frameInterval / substeps; }
  // The frame that sample j is, or -1.
  std::int64_t frameOfSample(std::int64_t j) const {
    if (j < leadIn || (j - leadIn) % substeps != 0) return -1;
    return (j - leadIn) / substeps;
  }
};

}  // namespace spp::pipeline
