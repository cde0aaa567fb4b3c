#include "output/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "output/io_error.h"

namespace spp::output {
namespace {

std::string failure(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

constexpr std::size_t kBufferBytes = 1 << 20;

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // A device or a pipe (/dev/null, /dev/stdout, a FIFO) is written in place:
  // renaming over it would replace the device with a regular file.
  struct stat st {};
  const bool special = ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  temporary_ = special ? path_ : path_ + ".part-" + std::to_string(::getpid());
  // Large writes: the CSV of a long run is tens of megabytes. The buffer is
  // ours (without one, glibc keeps its 4 KiB whatever size is asked for),
  // made before the FILE it would leak.
  buffer_ = std::make_unique<char[]>(kBufferBytes);
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) throw IoError(failure("write", path_));
  std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    if (temporary_ != path_) std::remove(temporary_.c_str());
  }
}

void AtomicFile::commit() {
  const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
  const int savedErrno = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    if (!written) errno = savedErrno;
    const std::string message = failure("write", path_);
    if (temporary_ != path_) std::remove(temporary_.c_str());
    throw IoError(message);
  }
  if (temporary_ == path_) return;
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string message = failure("rename the finished file to", path_);
    std::remove(temporary_.c_str());
    throw IoError(message);
  }
}

}  // namespace spp::output
