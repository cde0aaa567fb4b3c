#include "pipeline/svg_still.h"

#include "pipeline/figure_output.h"

namespace spp::pipeline {

void SvgStillWriter::describe(std::int64_t, const frame::Frame& frame) { frame_ = frame; }

void SvgStillWriter::finish() {
  if (frame_) writeFigure(*frame_, path_);
}

}  // namespace spp::pipeline
