#include "output/frame_sequence.h"

#include <algorithm>
#include <cstdio>

#include "output/png_writer.h"

namespace spp::output {
FrameSequenceWriter::FrameSequenceWriter(std::string directory, int width, int height, int pngLevel)
    : directory_(std::move(directory)), width_(width), height_(height), level_(pngLevel) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers = std::min(cores, 4u);
  maxQueued_ = workers;
  for (unsigned i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
}

FrameSequenceWriter::~FrameSequenceWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  for (std::thread& w : workers_) w.join();
}

std::string FrameSequenceWriter::frameName(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(index));
  return name;
}

void FrameSequenceWriter::rethrow() {
  if (failure_) std::rethrow_exception(failure_);
}

void FrameSequenceWriter::submit(std::int64_t index, const std::vector<std::uint8_t>& pixels) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < maxQueued_ || failure_; });
  rethrow();
  std::vector<std::uint8_t> copy;
  if (!spare_.empty()) {
    copy = std::move(spare_.back());
    spare_.pop_back();
  }
  copy.assign(pixels.begin(), pixels.end());
  queue_.push_back({index, std::move(copy)});
  lock.unlock();
  changed_.notify_all();
}

void FrameSequenceWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && busyWorkers_ == 0) || failure_; });
  rethrow();
}

void FrameSequenceWriter::work() {
  while (true) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busyWorkers_;
    const bool skip = failure_ != nullptr;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr error;
    if (!skip) {
      try {
        writePng(directory_ + "/" + frameName(job.index), job.pixels.data(), width_, height_,
                 level_);
      } catch (...) {
        error = std::current_exception();
      }
    }
    lock.lock();
    if (error && !failure_) failure_ = error;
    spare_.push_back(std::move(job.pixels));
    --busyWorkers_;
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace spp::output
