#pragma once

#include <cstdint>
#include <vector>

namespace spp::output {

// Where the finished frames of a render go, as pixels: a PNG sequence, a
// video or GIF through ffmpeg. The render loop hands every frame to every
// sink in order and knows nothing else of them. A sink destroyed without
// finish() leaves nothing at its final names but what discard() did not
// remove. (A sink that wants the frame's description, not its pixels, is a
// pipeline::DescriptionSink.)
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Before the first frame: how many the run has.
  virtual void begin(std::int64_t /*frames*/) {}
  // Whether the sink takes frame `index`: a resumed PNG sequence has the
  // frames before it already. The loop draws a frame only if some sink takes it.
  virtual bool wants(std::int64_t /*index*/) const { return true; }
  // Frame `index` (0, 1, ...): RGBA, bottom row first, as the renderer leaves
  // it; valid only during the call. Throws IoError.
  virtual void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) = 0;
  // Every frame was written: complete the output. Throws IoError.
  virtual void finish() = 0;
  // The run failed and its output is worthless (a numerical blow-up): remove
  // what this sink wrote.
  virtual void discard() = 0;
};

}  // namespace spp::output
