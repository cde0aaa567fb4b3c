#pragma once

#include <functional>

#include "pipeline/render_outputs.h"
#include "scene/scene.h"

// `spp render` over the ranks of a job. The frames still to draw are split
// into one contiguous range a rank; each rank runs the scene through the
// same render loop as one process (pipeline::renderScene), drawing only its
// range, so its frames are byte for byte the one-process frames. Rank 0
// plans the folder (--resume, --force, the incomplete mark) before any
// worker writes, and writes run.json only once every range is on disk.
// A video is encoded by rank 0 at the end, from the frames on disk (with
// --no-frames, from a folder VIDEO.spp-frames beside it, removed after):
// the ranks must share the file system, as on every cluster.
//
// Rank 0 makes one pass over the run first (pipeline::sharedPass): it takes
// a checkpoint of the integrator for each range, before the range's first
// frame by the trail's length, and sends it with the range as soon as it has
// it; each rank takes the run up there, so no rank integrates what lies
// before its range. Where the frames need the whole run first (the `fit`
// camera, the portrait layouts) that pass is the prepass, and its bounds and
// path go with the ranges too.
// A rank lost while drawing has its whole range dealt again to a rank that
// finished its own; with none left, rank 0 names the rank and the frames
// and leaves the folder as an interrupted run, which --resume continues.
namespace spp::distributed {

// Called on every rank in place of pipeline::renderToOutputs; a worker's
// process ends there (leave()) when the job is done. A still is rank 0's alone.
pipeline::RenderReport render(const scene::Scene& scene, const pipeline::RenderOutputs& given,
                              const pipeline::FrameProgress& onFrame,
                              const std::function<void(const pipeline::RenderStart&)>& started,
                              const pipeline::TimeProgress& onTime);

}  // namespace spp::distributed
