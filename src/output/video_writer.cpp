#include "output/video_writer.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "output/io_error.h"
#include "output/output_paths.h"

namespace spp::output {
namespace {

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// yuv420p needs even sides: padded with the background's white.
const char* kEvenSides = "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white";

// What ffmpeg does with the piped frames, by format. The x264 preset and the
// VP9 speed are chosen on speed and size (docs/commands.md quotes them).
std::string encoderFor(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4:
      return std::string("-vf 'vflip,") + kEvenSides +
             "' -c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart -f mp4";
    case VideoFormat::kWebm:
      return std::string("-vf 'vflip,") + kEvenSides +
             "' -c:v libvpx-vp9 -pix_fmt yuv420p -b:v 0 -crf 33 -deadline realtime -cpu-used 8 "
             "-row-mt 1 -f webm";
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

VideoWriter::VideoWriter(std::string path, VideoFormat format, int width, int height, double fps)
    : path_(std::move(path)), format_(format) {
  checkVideoTarget(path_);
  const std::filesystem::path p(path_);
  const std::string prefix = ".part-" + std::to_string(::getpid()) + "-";
  temporary_ = (p.parent_path() / (prefix + p.filename().string())).string();
  const std::string target = format == VideoFormat::kGif ? temporary_ + ".mkv" : temporary_;
  if (format == VideoFormat::kGif) stage_ = temporary_ + ".mkv";
  const std::string command = "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s " +
                              std::to_string(width) + "x" + std::to_string(height) + " -r " +
                              std::to_string(fps) + " -i - " + encoderFor(format) + " " +
                              shellQuoted(target);
  pipe_ = ::popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw IoError("cannot start ffmpeg for " + path_);
}

VideoWriter::~VideoWriter() { discard(); }

void VideoWriter::removeTemporaries() {
  std::error_code error;
  std::filesystem::remove(temporary_, error);
  if (!stage_.empty()) {
    std::filesystem::remove(stage_, error);
    std::filesystem::remove(stage_ + ".palette.png", error);
  }
}

void VideoWriter::discard() {
  if (pipe_ != nullptr) {
    ::pclose(pipe_);
    pipe_ = nullptr;
  }
  removeTemporaries();
}

void VideoWriter::write(std::int64_t, const std::vector<std::uint8_t>& pixels) {
  if (std::fwrite(pixels.data(), 1, pixels.size(), pipe_) != pixels.size()) {
    throw IoError("cannot write " + path_ + ": ffmpeg stopped reading");
  }
}

void VideoWriter::finish() {
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  auto failed = [&](int code) {
    removeTemporaries();
    throw IoError("cannot write " + path_ + ": ffmpeg failed (exit status " + std::to_string(code) +
                  ")");
  };
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    failed(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  if (format_ == VideoFormat::kGif) {
    // Two passes over the kept frames: a palette of the whole video, then
    // the frames in it, error-diffused, looping forever.
    const std::string palette = stage_ + ".palette.png";
    int code = run("ffmpeg -y -loglevel error -i " + shellQuoted(stage_) +
                   " -vf palettegen=stats_mode=full " + shellQuoted(palette));
    if (code != 0) failed(code);
    code =
        run("ffmpeg -y -loglevel error -i " + shellQuoted(stage_) + " -i " + shellQuoted(palette) +
            " -lavfi paletteuse=dither=sierra2_4a -loop 0 -f gif " + shellQuoted(temporary_));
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
