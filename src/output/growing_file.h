#pragma once

#include <cstdio>
#include <memory>
#include <string>

namespace spp::output {

// A file written while its content is still being made (a sweep's table,
// row by row as points finish), so that a run killed half way keeps what it
// had: it grows under NAME.partial, which only ever holds whole records (the
// caller flushes after whole records; a failed flush cuts the file back to
// the last one), and commit() renames it to NAME. Destroyed without commit(),
// NAME.partial stays with every record flushed; nothing half-written is ever
// at NAME, and a complete NAME is never overwritten by a later run's partial
// one. A device or a pipe is written directly, as by AtomicFile. Throws IoError.
class GrowingFile {
 public:
  explicit GrowingFile(std::string path);
  // Goes on with the NAME.partial an earlier run left (a resumed sweep):
  // its first `keep` bytes, the whole records read back, stay and the rest is
  // cut off; records follow them.
  GrowingFile(std::string path, long keep);
  ~GrowingFile();
  GrowingFile(const GrowingFile&) = delete;
  GrowingFile& operator=(const GrowingFile&) = delete;

  std::FILE* handle() { return file_; }
  // Where the records are until commit(): NAME.partial (NAME for a device).
  const std::string& partialPath() const { return partial_; }
  // Hands what is buffered to the file; call it only after a whole record.
  void flush();
  // Flushes, closes and renames to the final name.
  void commit();

 private:
  std::string path_;
  std::string partial_;
  // stdio's buffer, ours: setvbuf without one keeps glibc's 4 KiB whatever
  // size it is asked for, and a full buffer is written out mid-record (a
  // sweep killed after 1.5 s left half a row). It outlives the FILE: the
  // destructor and commit() close the file before it is freed.
  std::unique_ptr<char[]> buffer_;
  std::FILE* file_ = nullptr;
  long whole_ = 0;  // bytes of whole records on disk
};

}  // namespace spp::output
