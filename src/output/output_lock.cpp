#include "output/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "output/io_error.h"

namespace spp::output {
namespace {

namespace fs = std::filesystem;

std::string readAll(int fd) {
  std::string text;
  char buffer[512];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

bool special(const std::string& path) {
  struct stat st {};
  return path == "-" ||
         (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode));
}

}  // namespace

OutputLock OutputLock::forFolder(const std::string& directory, const std::string& holder) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (!fs::is_directory(directory, error))
    throw IoError("cannot write into " + directory + ": it is not a folder, nor can it be made");
  return OutputLock(directory, (fs::path(directory) / ".spp-lock").string(), holder);
}

OutputLock OutputLock::forFile(const std::string& path, const std::string& holder) {
  if (special(path)) return OutputLock();
  const fs::path p(path);
  return OutputLock(path, (p.parent_path() / ("." + p.filename().string() + ".spp-lock")).string(),
                    holder);
}

OutputLock::OutputLock(const std::string& output, std::string lockPath, const std::string& holder)
    : lockPath_(std::move(lockPath)) {
  // The holder unlinks the file before it lets go: a lock taken on a file
  // that was unlinked meanwhile is no lock, and is taken again on the new one.
  for (;;) {
    fd_ = ::open(lockPath_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw IoError("cannot write " + output + ": cannot make its lock file " + lockPath_ + ": " +
                    std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      std::string running = readAll(fd_);
      ::close(fd_);
      fd_ = -1;
      if (why != EWOULDBLOCK) throw IoError("cannot lock " + output + ": " + std::strerror(why));
      if (running.empty()) running = "another spp";
      throw OutputBusy(output + " is being written by a running spp (pid " + running +
                       "): wait for it to end, or stop it, or choose another output");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(lockPath_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
  }
  const std::string text = std::to_string(::getpid()) + ": " + holder + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, text.data(), text.size()) < 0) {
    // The lock holds without its note; the message of whoever is turned away
    // says less, nothing more.
  }
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : lockPath_(std::move(other.lockPath_)), fd_(std::exchange(other.fd_, -1)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    lockPath_ = std::move(other.lockPath_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() {
  if (fd_ < 0) return;
  ::unlink(lockPath_.c_str());
  ::close(fd_);
  fd_ = -1;
}

}  // namespace spp::output
