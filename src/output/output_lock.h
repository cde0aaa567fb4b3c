#pragma once

#include <string>

namespace spp::output {

// An exclusive hold on one output (a render's frame folder, a video, a
// figure, a table) for as long as the object lives, so that two spp
// processes never write into the same output: flock(2) on a lock file, which
// the kernel releases however the holder ends (a killed holder's lock is
// simply taken over). The lock file holds the holder's pid and command line,
// for the message of the process it turns away; it is removed on release.
// Moving only.
class OutputLock {
 public:
  // DIR/.spp-lock for a folder (made when missing); .NAME.spp-lock beside a
  // file. Throws OutputBusy naming the running holder, IoError when the lock
  // file cannot be made. A path that is a device or a pipe (/dev/null) and
  // "-" (standard output) take no lock.
  static OutputLock forFolder(const std::string& directory, const std::string& holder);
  static OutputLock forFile(const std::string& path, const std::string& holder);

  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

 private:
  OutputLock(const std::string& output, std::string lockPath, const std::string& holder);
  OutputLock() = default;
  void release();

  std::string lockPath_;
  int fd_ = -1;
};

}  // namespace spp::output
