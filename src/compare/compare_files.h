#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "compare/image_compare.h"

namespace spp::compare {

// What was given cannot be compared (exit code 2): a file that is not a PNG,
// images of different sizes, a file against a folder, a path that is not there.
class CompareInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FileComparison {
  enum class Status { kSame, kDiffer, kMissing, kExtra };
  std::string name;  // the frame's file name, or the expected file's path
  std::string expectedPath, actualPath;
  Status status = Status::kSame;
  Comparison metrics;
  std::string diffPath;  // the difference image written, if any

  // "frame_00003.png: 12 pixels (...)" or "frame_00009.png: missing from B".
  std::string describe() const;
};

struct CompareOptions {
  Thresholds thresholds;
  std::string diffDirectory;  // where difference images go; empty: none
};

// Two PNG files, or two folders of PNG files matched by name (a file in only
// one of them is a difference), by decoded pixels. Throws CompareInputError.
std::vector<FileComparison> comparePaths(const std::string& expected, const std::string& actual,
                                         const CompareOptions& options);

// One pair of images already in memory, for the golden tests.
FileComparison compareImagePair(const std::string& name, const output::Image& expected,
                                const output::Image& actual, const CompareOptions& options);

}  // namespace spp::compare
