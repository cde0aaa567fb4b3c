#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "output/frame_sink.h"
#include "util/enum_names.h"
#include "util/worker_pool.h"

namespace spp::output {

// The videos spp makes, chosen by the file's extension.
enum class VideoFormat {
  kMp4,   // H.264, yuv420p: what every player plays
  kWebm,  // VP9, yuv420p: for the web
  kGif,   // a palette made from the frames themselves, dithered, looping
};
inline constexpr util::NameTable<VideoFormat, 3> kVideoExtensions{{
    {".mp4", VideoFormat::kMp4},
    {".webm", VideoFormat::kWebm},
    {".gif", VideoFormat::kGif},
}};

// The format of a path by its extension (any case), or nothing.
std::optional<VideoFormat> videoFormatOf(const std::string& path);

// The ffmpeg program's version ("5.1.9-0+deb12u1"), or "not installed".
std::string ffmpegVersion();

// Before any work: ffmpeg is installed and the path can be written. Throws
// IoError (exit code 1).
void checkVideoTarget(const std::string& path);

// A video made by the ffmpeg program from raw frames piped to it as they are
// drawn (no PNG round trip). Written under a temporary name beside the target
// and renamed by finish(); destroyed unfinished or discarded, it leaves
// nothing. A GIF takes two more passes at finish(): its frames are kept in a
// lossless intermediate file meanwhile, so that the palette is made from all
// of them without holding them in memory. Throws IoError, also when ffmpeg
// fails.
class VideoWriter : public FrameSink {
 public:
  // `crf`: the constant-quality factor of H.264 (0-51, x264's default 23)
  // or VP9 (0-63, 33 here); none for a GIF.
  VideoWriter(std::string path, VideoFormat format, int width, int height, double fps,
              std::optional<int> crf = {});
  ~VideoWriter() override;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // RGBA, bottom row first; frames come in order. Copies the pixels and
  // queues them; rethrows a failure of an earlier frame's write.
  void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) override;
  void finish() override;
  void discard() override;

 private:
  void removeTemporaries();
  // Why ffmpeg failed, from what it wrote to its log: "no space left on
  // device" where it says so, else its last line, else `fallback`.
  std::string failureOf(const std::string& fallback) const;
  // Waits for the queued frames; rethrows the first failure to write one.
  void drain();

  std::string path_;
  VideoFormat format_;
  int width_, height_;
  std::string temporary_;  // the video before it is complete
  std::string stage_;      // a GIF's lossless frames and palette, before its passes
  std::string log_;        // ffmpeg's standard error, kept out of the terminal
  std::FILE* pipe_ = nullptr;
  std::mutex spareMutex_;
  std::vector<std::vector<std::uint8_t>> spare_;  // buffers of frames written
  std::vector<std::uint8_t> yuv_;                 // the writer thread's frame
  std::unique_ptr<util::WorkerPool> writer_;      // one thread; stopped before the pipe closes
};

}  // namespace spp::output
