#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "compare/compare_files.h"
#include "compare/compare_report.h"
#include "output/png_reader.h"
#include "output/png_writer.h"

// The golden-image harness. A test hands in the image it made; the harness
// keeps it as SPP_GOLDEN_OUT/actual/NAME.png (what scripts/update_goldens.sh
// copies from), compares it by decoded pixels with tests/golden/NAME.png,
// and on a failure writes the expected, actual and difference images to
// SPP_GOLDEN_OUT/failures/ and lists them in SPP_GOLDEN_OUT/report.html.
// It never writes a golden: a test cannot compare an image with itself.
namespace spp::test {

namespace fs = std::filesystem;

inline fs::path goldenDir() { return fs::path(SPP_SOURCE_DIR) / "tests" / "golden"; }
inline fs::path goldenOut() { return fs::path(SPP_GOLDEN_OUT); }

// Every failure of this process, for the report written at its end.
inline std::vector<compare::FileComparison>& goldenFailures() {
  static std::vector<compare::FileComparison> failures;
  return failures;
}

class GoldenReport : public testing::Environment {
 public:
  void TearDown() override {
    const fs::path page = goldenOut() / "report.html";
    std::error_code error;
    if (goldenFailures().empty()) {
      fs::remove(page, error);
      return;
    }
    compare::writeHtmlReport(page.string(), goldenFailures(), compare::Thresholds{},
                             "spp golden images: failures");
    std::printf("golden report: %s\n", page.c_str());
  }
};

// Compares `actual` with its golden; the assertion's message names the
// three images of a failure.
inline testing::AssertionResult matchesGolden(const std::string& name,
                                              const output::Image& actual) {
  fs::create_directories(goldenOut() / "actual");
  const fs::path actualPath = goldenOut() / "actual" / (name + ".png");
  output::writePng(actualPath.string(), actual, 9);
  const fs::path goldenPath = goldenDir() / (name + ".png");
  if (!fs::exists(goldenPath)) {
    return testing::AssertionFailure()
           << "no golden " << goldenPath.string() << " (the image " << actualPath.string()
           << " is made; bash scripts/update_goldens.sh adds it)";
  }
  const output::Image expected = output::readPng(goldenPath.string());
  const fs::path failures = goldenOut() / "failures";
  compare::FileComparison r;
  try {
    r = compare::compareImagePair(name + ".png", expected, actual, {{}, failures.string()});
  } catch (const compare::CompareInputError& e) {
    return testing::AssertionFailure() << e.what();
  }
  if (r.status == compare::FileComparison::Status::kSame) return testing::AssertionSuccess();
  fs::create_directories(failures);
  const fs::path expectedCopy = failures / (name + ".expected.png");
  const fs::path actualCopy = failures / (name + ".actual.png");
  fs::copy_file(goldenPath, expectedCopy, fs::copy_options::overwrite_existing);
  fs::copy_file(actualPath, actualCopy, fs::copy_options::overwrite_existing);
  r.expectedPath = expectedCopy.string();
  r.actualPath = actualCopy.string();
  {
    static std::mutex lock;
    std::lock_guard guard(lock);
    goldenFailures().push_back(r);
  }
  return testing::AssertionFailure() << name << " differs from its golden: " << r.metrics.summary()
                                     << "; expected " << expectedCopy.string() << ", actual "
                                     << actualCopy.string() << ", difference " << r.diffPath;
}

}  // namespace spp::test
