#include "output/frame_sequence.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "output/io_error.h"
#include "output/png_writer.h"

namespace spp::output {
namespace {

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

unsigned encoderThreads() { return std::min(util::WorkerPool::hardwareThreads(), 4u); }

void makeDirectory(const std::string& directory, bool& made) {
  std::error_code error;
  made = std::filesystem::create_directories(directory, error);
  if (error) throw IoError("cannot create the folder " + directory + ": " + error.message());
}

// frame_NNNNN.png, five digits or more, at or beyond `count`.
bool isFrameAtOrBeyond(const std::string& file, std::int64_t count) {
  if (!file.starts_with("frame_") || !file.ends_with(".png")) return false;
  const std::string digits = file.substr(6, file.size() - 10);
  if (digits.size() < 5 || digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  return std::stoll(digits) >= count;
}

}  // namespace

FrameSequenceWriter::FrameSequenceWriter(std::string directory, int width, int height, int pngLevel,
                                         std::int64_t resumeAt)
    : directory_(std::move(directory)),
      width_(width),
      height_(height),
      level_(pngLevel),
      resumeAt_(resumeAt),
      encoders_(encoderThreads(), encoderThreads()) {
  makeDirectory(directory_, madeDirectory_);
}

std::string FrameSequenceWriter::frameName(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(index));
  return name;
}

std::vector<std::uint8_t> FrameSequenceWriter::spareBuffer() {
  std::lock_guard lock(spareMutex_);
  if (spare_.empty()) return {};
  std::vector<std::uint8_t> buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

void FrameSequenceWriter::write(std::int64_t index, const std::vector<std::uint8_t>& pixels) {
  if (index + 1 == resumeAt_) {
    // The last frame kept: the same scene draws it to the same bytes.
    const std::string path = directory_ + "/" + frameName(index);
    if (encodePng(pixels.data(), width_, height_, level_) != readBytes(path)) {
      throw OutputConflict(path + " is not this scene's frame " + std::to_string(index) +
                           ": the folder's frames are another run's (render again with --force)");
    }
    return;
  }
  if (index < resumeAt_) return;
  std::vector<std::uint8_t> copy = spareBuffer();
  copy.assign(pixels.begin(), pixels.end());
  frames_ = std::max(frames_, index + 1);
  // The task owns its pixels; they go back to the spares when it is done.
  auto job = std::make_shared<std::vector<std::uint8_t>>(std::move(copy));
  encoders_.submit([this, index, job] {
    writePng(directory_ + "/" + frameName(index), job->data(), width_, height_, level_);
    std::lock_guard lock(spareMutex_);
    spare_.push_back(std::move(*job));
  });
}

void FrameSequenceWriter::finish() {
  encoders_.wait();
  // Frames a longer earlier run left in the folder would pass for part of this one.
  const std::int64_t count = total_ >= 0 ? total_ : frames_;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory_, error)) {
    if (isFrameAtOrBeyond(entry.path().filename().string(), count))
      std::filesystem::remove(entry.path(), error);
  }
}

void FrameSequenceWriter::discard() {
  try {
    encoders_.wait();
  } catch (const std::exception&) {
    // The run has failed already; its first error is the one reported.
  }
  std::error_code error;
  for (std::int64_t i = resumeAt_; i < frames_; ++i)
    std::filesystem::remove(directory_ + "/" + frameName(i), error);
  if (madeDirectory_ && std::filesystem::is_empty(directory_, error))
    std::filesystem::remove(directory_, error);
}

}  // namespace spp::output
