#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace spp::output {

// DIR/frame_00000.png, frame_00001.png, ...: encoded on worker threads (one a
// core) while the caller draws the next frame: on llvmpipe a 720p frame takes
// about 2 ms to draw and 5-7 ms to encode. At most one frame a worker waits,
// so memory stays bounded.
class FrameSequenceWriter {
 public:
  FrameSequenceWriter(std::string directory, int width, int height, int pngLevel);
  ~FrameSequenceWriter();
  FrameSequenceWriter(const FrameSequenceWriter&) = delete;
  FrameSequenceWriter& operator=(const FrameSequenceWriter&) = delete;

  // Copies the pixels (RGBA, bottom row first) and queues frame `index`.
  // Rethrows a failure of an earlier frame.
  void submit(std::int64_t index, const std::vector<std::uint8_t>& pixels);
  // Waits for every queued frame; rethrows the first failure (IoError).
  void finish();

  static std::string frameName(std::int64_t index);  // "frame_00042.png"

 private:
  struct Job {
    std::int64_t index;
    std::vector<std::uint8_t> pixels;
  };
  void work();
  void rethrow();

  std::string directory_;
  int width_, height_, level_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<std::vector<std::uint8_t>> spare_;
  bool closing_ = false;
  std::exception_ptr failure_;
  std::size_t maxQueued_;
  int busyWorkers_ = 0;
  std::vector<std::thread> workers_;
};

}  // namespace spp::output
