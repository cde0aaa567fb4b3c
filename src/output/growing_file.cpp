#include "output/growing_file.h"

#include <stdio_ext.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "output/io_error.h"

namespace spp::output {
namespace {

// Records leave the buffer only when flush() says they are whole: callers
// flush before this much is written (sweep_run.cpp: 2,048 rows under 256
// bytes each).
constexpr std::size_t kBufferBytes = 1 << 20;

std::string failure(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

}  // namespace

GrowingFile::GrowingFile(std::string path) : path_(std::move(path)) {
  struct stat st {};
  const bool special = ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  partial_ = special ? path_ : path_ + ".partial";
  buffer_ = std::make_unique<char[]>(kBufferBytes);  // before the FILE it would leak
  file_ = std::fopen(partial_.c_str(), "wb");
  if (file_ == nullptr) throw IoError(failure("write", partial_));
  std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes);
}

GrowingFile::GrowingFile(std::string path, long keep) : path_(std::move(path)) {
  partial_ = path_ + ".partial";
  if (::truncate(partial_.c_str(), keep) != 0) throw IoError(failure("write", partial_));
  // Not "ab": ftell, which flush() counts the whole records by, is exact
  // after a seek.
  buffer_ = std::make_unique<char[]>(kBufferBytes);
  file_ = std::fopen(partial_.c_str(), "r+b");
  if (file_ == nullptr) throw IoError(failure("write", partial_));
  std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes);
  if (std::fseek(file_, keep, SEEK_SET) != 0) {
    const std::string message = failure("write", partial_);
    std::fclose(file_);
    file_ = nullptr;
    throw IoError(message);
  }
  whole_ = keep;
}

GrowingFile::~GrowingFile() {
  if (file_ == nullptr) return;
  // What was not flushed may end inside a record: it never reaches the file.
  __fpurge(file_);
  std::fclose(file_);
}

void GrowingFile::flush() {
  if (std::fflush(file_) == 0 && !std::ferror(file_)) {
    whole_ = std::ftell(file_);
    return;
  }
  const std::string message = failure("write", partial_);
  // Whatever of the last records reached the disk is cut off, and what is
  // still buffered dropped (closing would write it): the partial file keeps
  // whole records only.
  __fpurge(file_);
  std::clearerr(file_);
  if (partial_ != path_) (void)::truncate(partial_.c_str(), whole_);
  throw IoError(message);
}

void GrowingFile::commit() {
  flush();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw IoError(failure("write", partial_));
  if (partial_ == path_) return;
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw IoError(failure("rename the finished file to", path_));
}

}  // namespace spp::output
