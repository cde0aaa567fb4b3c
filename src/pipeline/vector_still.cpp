#include "pipeline/vector_still.h"

#include "pipeline/figure_output.h"

namespace spp::pipeline {

void VectorStillWriter::describe(std::int64_t, const frame::Frame& frame) { frame_ = frame; }

void VectorStillWriter::finish() {
  if (frame_) writeFigure(*frame_, path_);
}

}  // namespace spp::pipeline
