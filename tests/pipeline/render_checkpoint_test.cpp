#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "output/frame_sink.h"
#include "pipeline/frame_timing.h"
#include "pipeline/render_run.h"
#include "scene/scene_loader.h"
#include "simulation/run.h"

// A render loop taken up at a checkpoint of the shared pass draws the frames
// of the loop from t = 0, pixel for pixel: each rank of `mpirun spp render`
// starts so (src/distributed/render.cpp).
namespace spp::pipeline {
namespace {

using Pixels = std::vector<std::uint8_t>;

// Keeps the frames in [first, end).
class Capture : public output::FrameSink {
 public:
  explicit Capture(std::int64_t first = 0, std::int64_t end = INT64_MAX)
      : first_(first), end_(end) {}
  bool wants(std::int64_t k) const override { return k >= first_ && k < end_; }
  void write(std::int64_t k, const Pixels& pixels) override { frames[k] = pixels; }
  void finish() override {}
  void discard() override {}
  std::map<std::int64_t, Pixels> frames;

 private:
  std::int64_t first_, end_;
};

scene::Scene smallScene(std::vector<scene::Override> overrides) {
  overrides.push_back({"time.duration", "3.0"});
  overrides.push_back({"render.width", "128"});
  overrides.push_back({"render.height", "72"});
  return scene::loadScene(std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml", overrides);
}

std::map<std::int64_t, Pixels> fromStart(const scene::Scene& scene) {
  Capture all;
  renderScene(scene, {&all}, {});
  return all.frames;
}

struct Case {
  const char* name;
  std::vector<scene::Override> overrides;
};

TEST(RenderCheckpoint, EachRangeDrawnFromItsCheckpointIsTheOneProcessFrames) {
  const Case cases[] = {
      // A trail short enough to be on screen whole: a lead-in cut short shows.
      {"the default camera, a short trail", {{"render.trail", "2.0"}}},
      {"the fit camera and the portrait beside it (a prepass)",
       {{"render.camera", "\"fit\""}, {"render.layout", "\"both\""}, {"render.trail", "2.0"}}},
      {"rk4", {{"integrator.method", "\"rk4\""}, {"render.trail", "1.5"}}},
      {"a trail longer than the view", {{"render.trail", "40.0"}}},
      {"no transient: the trail starts with the run", {{"time.transient", "0.0"}}},
  };
  for (const Case& c : cases) {
    const scene::Scene scene = smallScene(c.overrides);
    const std::int64_t frames = FrameTiming::of(scene).frames;
    ASSERT_GE(frames, 20) << c.name;
    const std::map<std::int64_t, Pixels> whole = fromStart(scene);
    ASSERT_EQ(static_cast<std::int64_t>(whole.size()), frames) << c.name;
    // Ranges as three ranks would have them (the first one rank 0's, resumed).
    const std::vector<std::int64_t> firsts{1, frames / 3, 2 * frames / 3};
    std::vector<std::size_t> told;
    const SharedPass pass = sharedPass(
        scene, firsts, [&](std::size_t i, const simulation::Checkpoint&) { told.push_back(i); });
    EXPECT_EQ(told, (std::vector<std::size_t>{0, 1, 2})) << c.name;
    ASSERT_EQ(pass.checkpoints.size(), firsts.size()) << c.name;
    EXPECT_EQ(pass.prepass.has_value(), needsPrepass(scene)) << c.name;
    for (std::size_t i = 0; i < firsts.size(); ++i) {
      const std::int64_t end = i + 1 < firsts.size() ? firsts[i + 1] : frames;
      Capture range(firsts[i], end);
      RenderFrom from;
      from.checkpoint = &pass.checkpoints[i];
      if (pass.prepass) from.prepass = &*pass.prepass;
      renderScene(scene, {&range}, {}, {}, from);
      ASSERT_EQ(static_cast<std::int64_t>(range.frames.size()), end - firsts[i]) << c.name;
      for (const auto& [k, pixels] : range.frames)
        EXPECT_TRUE(pixels == whole.at(k)) << c.name << ": frame " << k << " from checkpoint " << i;
    }
  }
}

TEST(RenderCheckpoint, AStartAtTheFramesOwnSampleWouldCutItsTrail) {
  // Why the checkpoints lie a trail before their frame: taken up at the
  // frame's own sample, the loop draws it with too short a trail.
  const scene::Scene scene = smallScene({});
  const FrameTiming timing = FrameTiming::of(scene);
  const std::int64_t k = timing.frames / 2;
  const std::map<std::int64_t, Pixels> whole = fromStart(scene);
  simulation::CheckpointRequest request;
  request.beforeSamples = {timing.leadIn + k * timing.substeps};
  std::vector<simulation::Checkpoint> taken;
  request.onCheckpoint = [&](std::size_t, const simulation::Checkpoint& c) {
    taken.push_back(c);
    return false;
  };
  simulation::run(scene.run, timing.clock(), {}, request);
  ASSERT_EQ(taken.size(), 1u);
  Capture range(k, k + 1);
  RenderFrom from;
  from.checkpoint = &taken[0];
  renderScene(scene, {&range}, {}, {}, from);
  ASSERT_EQ(range.frames.size(), 1u);
  EXPECT_FALSE(range.frames.at(k) == whole.at(k));
}

}  // namespace
}  // namespace spp::pipeline
