#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "frame/frame.h"
#include "frame/particle_view.h"
#include "output/frame_sink.h"
#include "scene/scene.h"
#include "simulation/run.h"

namespace spp::pipeline {

struct RenderReport {
  std::int64_t frames = 0;
  double seconds = 0;  // the whole run: simulation, drawing, encoding
  // Of it, the pass that simulates the run once before the first frame where
  // the frames need the whole path (the fit camera, the portrait layouts);
  // 0 where there was none.
  double prepassSeconds = 0;
  double framesPerSecond = 0;
  std::int64_t resumedAt = 0;  // frames kept from an interrupted run
  std::string renderer;        // GL version and renderer
};

// Called after each frame with (frames done, frames in all).
using FrameProgress = std::function<void(std::int64_t done, std::int64_t total)>;
// Called while no frame is drawn yet (the transient, the first pass) with the
// time reached and the time it runs to.
using TimeProgress = std::function<void(double t, double until)>;

// What the frames need of the whole run before the first is drawn: the
// path's bounds from the first frame on, for the `fit` camera, and for a
// portrait layout the (phi, psi) path of every sample.
struct Prepass {
  frame::PathBounds bounds;
  std::vector<frame::Vec2> phasePath;
};
bool needsPrepass(const scene::Scene& scene);

// Where renderScene's loop starts, and what it is given of an earlier pass
// over the same scene (sharedPass). Left empty: from t = 0, and the loop
// makes its own prepass where the scene needs one.
struct RenderFrom {
  // A checkpoint that sharedPass took for frame k: the loop draws frame k and
  // every later one as the loop from t = 0 draws them (the earlier frames
  // it cannot draw: no sink may want them).
  const simulation::Checkpoint* checkpoint = nullptr;
  const Prepass* prepass = nullptr;  // the scene's, where it needs one
  double prepassSeconds = 0;         // what it took, for the report
};

// Simulates the scene, draws every frame of its layout and hands each, in
// order, to every sink; finishes them at the end. A numerical blow-up
// (SimulationFailure) makes every sink discard what it wrote. Throws
// InputError, SimulationFailure, RenderError or IoError.
RenderReport renderScene(const scene::Scene& scene, const std::vector<output::FrameSink*>& sinks,
                         const FrameProgress& onFrame, const TimeProgress& onTime = {},
                         const RenderFrom& from = {});

// The one pass over the run that a render shared by several processes
// makes: a checkpoint for each frame of `firstFrames` (ascending), from which
// a render loop (RenderFrom) draws that frame on, its trail already whole;
// and the prepass where the scene needs one. `onCheckpoint(i, c)` is told of
// each as soon as it is taken. Without a prepass the run stops at the last
// checkpoint. Throws SimulationFailure.
struct SharedPass {
  std::optional<Prepass> prepass;
  std::vector<simulation::Checkpoint> checkpoints;  // one for each of firstFrames
  double seconds = 0;
};
SharedPass sharedPass(
    const scene::Scene& scene, const std::vector<std::int64_t>& firstFrames,
    const std::function<void(std::size_t, const simulation::Checkpoint&)>& onCheckpoint = {},
    const TimeProgress& onTime = {});

}  // namespace spp::pipeline
