#include "output/video_writer.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "output/io_error.h"
#include "output/output_paths.h"
#include "output/yuv420.h"

namespace spp::output {
namespace {

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Whether ffmpeg is given yuv420p (converted on the writer thread), else
// RGBA as drawn.
bool takesYuv(VideoFormat format) { return format != VideoFormat::kGif; }

// What ffmpeg does with the piped frames, by format. The x264 settings are
// chosen on speed and size, measured on 300 frames of zigzag-1 (particle
// layout) and of the electric zigzag-2 (layout both) at 1280x720 on the
// 2-core build machine, x264 alone from yuv420p (CPU seconds, bytes):
//   ultrafast 1.5 s, 2.25 MB; superfast 2.9 s, 1.27 MB; veryfast 3.0 s,
//   0.61 MB; faster 5.1 s, 0.59 MB; medium 6.5 s, 0.56 MB;
//   veryfast with bframes=0: 2.1 s, 0.60 MB (zigzag-2: 1.9 s, 0.537 MB
//   against 2.55 s, 0.538 MB).
// B-frames buy nothing on flat-coloured frames that change little from one
// to the next, and cost x264 a third of its time: veryfast without them is
// the smallest file below 8 ms a frame. The VP9 speed likewise.
std::string encoderFor(VideoFormat format, std::optional<int> crf) {
  switch (format) {
    case VideoFormat::kMp4:
      return "-c:v libx264 -preset veryfast -x264-params bframes=0" +
             (crf ? " -crf " + std::to_string(*crf) : std::string()) +
             " -pix_fmt yuv420p -movflags +faststart -f mp4";
    case VideoFormat::kWebm:
      return "-c:v libvpx-vp9 -pix_fmt yuv420p -b:v 0 -crf " + std::to_string(crf.value_or(33)) +
             " -deadline realtime -cpu-used 8 -row-mt 1 -f webm";
    case VideoFormat::kGif:
      // Lossless RGB first: the palette is made from all frames at finish().
      return "-vf vflip -c:v libx264rgb -qp 0 -preset ultrafast -f matroska";
  }
  return "";
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::optional<VideoFormat> videoFormatOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return util::valueOf(kVideoExtensions, extension);
}

std::string ffmpegVersion() {
  std::string line;
  if (std::FILE* pipe = ::popen("ffmpeg -version 2>/dev/null", "r")) {
    char buffer[256] = {};
    if (std::fgets(buffer, sizeof buffer, pipe)) line = buffer;
    ::pclose(pipe);
  }
  // "ffmpeg version 5.1.9-0+deb12u1 Copyright ..."
  const std::string tag = "ffmpeg version ";
  if (!line.starts_with(tag)) return "not installed";
  line = line.substr(tag.size());
  return line.substr(0, line.find(' '));
}

void checkVideoTarget(const std::string& path) {
  if (run("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw IoError("cannot write " + path +
                  ": the ffmpeg program is not installed (apt-get install ffmpeg)");
  }
  checkOutputFile(path);
}

VideoWriter::VideoWriter(std::string path, VideoFormat format, int width, int height, double fps,
                         std::optional<int> crf)
    : path_(std::move(path)), format_(format), width_(width), height_(height) {
  checkVideoTarget(path_);
  const std::filesystem::path p(path_);
  const std::string prefix = ".part-" + std::to_string(::getpid()) + "-";
  temporary_ = (p.parent_path() / (prefix + p.filename().string())).string();
  const std::string target = format == VideoFormat::kGif ? temporary_ + ".mkv" : temporary_;
  if (format == VideoFormat::kGif) stage_ = temporary_ + ".mkv";
  log_ = temporary_ + ".log";
  const bool yuv = takesYuv(format);
  const std::string command =
      "ffmpeg -y -loglevel error -f rawvideo -pix_fmt " + std::string(yuv ? "yuv420p" : "rgba") +
      " -s " + std::to_string(yuv ? evenSide(width) : width) + "x" +
      std::to_string(yuv ? evenSide(height) : height) + " -r " + std::to_string(fps) + " -i - " +
      encoderFor(format, crf) + " " + shellQuoted(target) + " 2>" + shellQuoted(log_);
  pipe_ = ::popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw IoError("cannot start ffmpeg for " + path_);
  // A frame is megabytes: a pipe of 1 MiB (Linux's default is 64 KiB) takes
  // it in a few writes rather than dozens of wake-ups of ffmpeg.
  ::fcntl(::fileno(pipe_), F_SETPIPE_SZ, 1 << 20);
  writer_ = std::make_unique<util::WorkerPool>(1, 2);
}

VideoWriter::~VideoWriter() { discard(); }

void VideoWriter::removeTemporaries() {
  std::error_code error;
  std::filesystem::remove(temporary_, error);
  std::filesystem::remove(log_, error);
  if (!stage_.empty()) {
    std::filesystem::remove(stage_, error);
    std::filesystem::remove(stage_ + ".palette.png", error);
  }
}

std::string VideoWriter::failureOf(const std::string& fallback) const {
  std::ifstream in(log_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("No space left on device") != std::string::npos) return "no space left on device";
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.empty() ? fallback : fallback + " (ffmpeg: " + last + ")";
}

void VideoWriter::drain() {
  if (writer_) writer_->wait();
}

void VideoWriter::discard() {
  // The writer first: it may be blocked on the pipe that is closed next
  // (ffmpeg reads until it is closed, so that ends).
  writer_.reset();
  if (pipe_ != nullptr) {
    ::pclose(pipe_);
    pipe_ = nullptr;
  }
  removeTemporaries();
}

void VideoWriter::write(std::int64_t, const std::vector<std::uint8_t>& pixels) {
  std::vector<std::uint8_t> copy;
  {
    std::lock_guard lock(spareMutex_);
    if (!spare_.empty()) {
      copy = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  copy.assign(pixels.begin(), pixels.end());
  // The task owns its pixels; they go back to the spares when it is done.
  auto job = std::make_shared<std::vector<std::uint8_t>>(std::move(copy));
  writer_->submit([this, job] {
    const std::vector<std::uint8_t>* out = job.get();
    if (takesYuv(format_)) {
      rgbaBottomUpToYuv420(job->data(), width_, height_, yuv_);
      out = &yuv_;
    }
    if (std::fwrite(out->data(), 1, out->size(), pipe_) != out->size()) {
      throw IoError("cannot write " + path_ + ": " + failureOf("ffmpeg stopped reading"));
    }
    std::lock_guard lock(spareMutex_);
    spare_.push_back(std::move(*job));
  });
}

void VideoWriter::finish() {
  drain();
  writer_.reset();
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  auto failed = [&](int code) {
    const std::string why = failureOf("ffmpeg failed (exit status " + std::to_string(code) + ")");
    removeTemporaries();
    throw IoError("cannot write " + path_ + ": " + why);
  };
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    failed(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  if (format_ == VideoFormat::kGif) {
    // Two passes over the kept frames: a palette of the whole video, then
    // the frames in it, error-diffused, looping forever.
    const std::string palette = stage_ + ".palette.png";
    int code =
        run("ffmpeg -y -loglevel error -i " + shellQuoted(stage_) +
            " -vf palettegen=stats_mode=full " + shellQuoted(palette) + " 2>>" + shellQuoted(log_));
    if (code != 0) failed(code);
    code = run("ffmpeg -y -loglevel error -i " + shellQuoted(stage_) + " -i " +
               shellQuoted(palette) + " -lavfi paletteuse=dither=sierra2_4a -loop 0 -f gif " +
               shellQuoted(temporary_) + " 2>>" + shellQuoted(log_));
    if (code != 0) failed(code);
  }
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) {
    const std::string why = error.message();
    removeTemporaries();
    throw IoError("cannot write " + path_ + ": " + why);
  }
  removeTemporaries();
}

}  // namespace spp::output
