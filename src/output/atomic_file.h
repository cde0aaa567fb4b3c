#pragma once

#include <cstdio>
#include <memory>
#include <string>

namespace spp::output {

// A file that appears at its final name only when it is complete: it is
// written to a temporary name beside it and renamed by commit(). Destroyed
// without commit() (an error, an exception), it removes the temporary file,
// so nothing half-written is ever left at the final name. A path that is a
// device or a pipe is written directly. Throws IoError.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* handle() { return file_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames; reports a write error (ENOSPC) here.
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  std::unique_ptr<char[]> buffer_;  // stdio's; outlives the FILE, closed first
  std::FILE* file_ = nullptr;
};

}  // namespace spp::output
