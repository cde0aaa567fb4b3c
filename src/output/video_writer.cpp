#include "output/video_writer.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "output/io_error.h"

namespace spp::output {
namespace {

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

VideoWriter::VideoWriter(std::string path, int width, int height, double fps)
    : path_(std::move(path)) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw IoError("cannot write " + path_ + ": the ffmpeg program is not installed");
  }
  const std::filesystem::path p(path_);
  const std::filesystem::path folder = p.parent_path().empty() ? "." : p.parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw IoError("cannot write " + path_ + ": no folder " + folder.string());
  }
  temporary_ =
      (p.parent_path() / (".part-" + std::to_string(::getpid()) + "-" + p.filename().string()))
          .string();
  // yuv420p and even sizes: what players expect of H.264.
  const std::string command =
      "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
      std::to_string(height) + " -r " + std::to_string(fps) +
      " -i - -vf 'vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white' -c:v libx264 -preset veryfast "
      "-pix_fmt yuv420p -movflags +faststart -f mp4 " +
      shellQuoted(temporary_);
  pipe_ = ::popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw IoError("cannot start ffmpeg for " + path_);
}

VideoWriter::~VideoWriter() { discard(); }

void VideoWriter::discard() {
  if (pipe_ != nullptr) {
    ::pclose(pipe_);
    pipe_ = nullptr;
    std::error_code error;
    std::filesystem::remove(temporary_, error);
  }
}

void VideoWriter::write(std::int64_t, const std::vector<std::uint8_t>& pixels) {
  if (std::fwrite(pixels.data(), 1, pixels.size(), pipe_) != pixels.size()) {
    throw IoError("cannot write " + path_ + ": ffmpeg stopped reading");
  }
}

void VideoWriter::finish() {
  std::error_code error;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temporary_, error);
    throw IoError("cannot write " + path_ + ": ffmpeg failed (exit status " +
                  std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::filesystem::rename(temporary_, path_, error);
  if (error) {
    const std::string why = error.message();
    std::filesystem::remove(temporary_, error);
    throw IoError("cannot write " + path_ + ": " + why);
  }
}

}  // namespace spp::output
