#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "output/frame_sink.h"
#include "util/worker_pool.h"

namespace spp::output {

// DIR/frame_00000.png, frame_00001.png, ...: encoded on worker threads (one a
// core, at most four) while the caller draws the next frame: on llvmpipe a
// 720p frame takes about 2 ms to draw and 5-7 ms to encode. At most one frame
// a worker waits, so memory stays bounded. The folder is made if missing; at
// finish() frames a longer earlier run left there are removed.
class FrameSequenceWriter : public FrameSink {
 public:
  // With `resumeAt` > 0 the frames before it are already in the folder, from
  // an interrupted run of the same scene: the last of them is drawn again and
  // must be byte-identical to the file (else OutputConflict), and the writer
  // takes the frames from `resumeAt` on.
  FrameSequenceWriter(std::string directory, int width, int height, int pngLevel,
                      std::int64_t resumeAt = 0);

  void begin(std::int64_t frames) override { total_ = frames; }
  bool wants(std::int64_t index) const override { return index + 1 >= resumeAt_; }
  // Copies the pixels and queues the frame; rethrows a failure of an earlier one.
  void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) override;
  // Waits for every queued frame; rethrows the first failure (IoError).
  void finish() override;
  // Removes the frames written, and the folder if this writer made it.
  void discard() override;

  const std::string& directory() const { return directory_; }
  static std::string frameName(std::int64_t index);  // "frame_00042.png"

 private:
  std::vector<std::uint8_t> spareBuffer();

  std::string directory_;
  int width_, height_, level_;
  bool madeDirectory_ = false;
  std::int64_t resumeAt_ = 0;
  std::int64_t total_ = -1;  // the run's frames, once begin() says
  std::int64_t frames_ = 0;  // the highest index written, plus one
  std::mutex spareMutex_;
  std::vector<std::vector<std::uint8_t>> spare_;
  util::WorkerPool encoders_;  // last: its threads stop before the rest goes
};

}  // namespace spp::output
