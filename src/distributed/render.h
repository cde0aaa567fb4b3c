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
// Every rank still integrates from t = 0 up to its range (the render loop
// has no way in at a later time that keeps the bytes; docs/mpi.md
// gives what that costs and what the checkpoints the issue asks for need).
// A rank lost while drawing has its whole range dealt again to a rank that
// finished its own; with none left, rank 0 names the rank and the frames
// and leaves the folder as an interrupted run, which --resume continues.
namespace spp::distributed {

// Called on every rank in place of pipeline::renderToOutputs; a worker
// throws WorkerDone when the job is done. A still is rank 0's alone.
pipeline::RenderReport render(const scene::Scene& scene, const pipeline::RenderOutputs& given,
                              const pipeline::FrameProgress& onFrame,
                              const std::function<void(const pipeline::RenderStart&)>& started,
                              const pipeline::TimeProgress& onTime);

}  // namespace spp::distributed
