#include "compare/compare_files.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "output/io_error.h"
#include "output/png_reader.h"
#include "output/png_writer.h"

namespace spp::compare {
namespace {

namespace fs = std::filesystem;

output::Image load(const std::string& path) {
  try {
    return output::readPng(path);
  } catch (const output::IoError& e) {
    throw CompareInputError(e.what());
  }
}

std::set<std::string> pngNames(const fs::path& folder) {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".png")
      names.insert(entry.path().filename().string());
  }
  return names;
}

std::string diffName(const std::string& name) {
  const fs::path p(name);
  return p.stem().string() + ".diff.png";
}

FileComparison compareFiles(const std::string& name, const std::string& expectedPath,
                            const std::string& actualPath, const CompareOptions& options) {
  FileComparison r = compareImagePair(name, load(expectedPath), load(actualPath), options);
  r.expectedPath = expectedPath;
  r.actualPath = actualPath;
  return r;
}

}  // namespace

std::string FileComparison::describe() const {
  switch (status) {
    case Status::kSame:
      return name + ": " + (metrics.identical ? "identical" : "within the thresholds: ") +
             (metrics.identical ? "" : metrics.summary());
    case Status::kDiffer:
      return name + ": " + metrics.summary();
    case Status::kMissing:
      return name + ": only in the expected folder";
    case Status::kExtra:
      return name + ": only in the actual folder";
  }
  return name;
}

FileComparison compareImagePair(const std::string& name, const output::Image& expected,
                                const output::Image& actual, const CompareOptions& options) {
  FileComparison r;
  r.name = name;
  r.metrics = compareImages(expected, actual, options.thresholds.maxDiff);
  if (!r.metrics.sameSize) {
    throw CompareInputError(name + ": the images differ in size (" +
                            std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                            " against " + std::to_string(actual.width) + "x" +
                            std::to_string(actual.height) + ")");
  }
  r.status = r.metrics.matches(options.thresholds) ? FileComparison::Status::kSame
                                                   : FileComparison::Status::kDiffer;
  if (r.status == FileComparison::Status::kDiffer && !options.diffDirectory.empty()) {
    std::error_code error;
    fs::create_directories(options.diffDirectory, error);
    r.diffPath = (fs::path(options.diffDirectory) / diffName(name)).string();
    output::writePng(r.diffPath, differenceImage(expected, actual, options.thresholds.maxDiff), 6);
  }
  return r;
}

std::vector<FileComparison> comparePaths(const std::string& expected, const std::string& actual,
                                         const CompareOptions& options) {
  std::error_code error;
  for (const std::string& p : {expected, actual}) {
    if (!fs::exists(p, error)) throw CompareInputError(p + ": no such file or folder");
  }
  const bool folders = fs::is_directory(expected, error);
  if (folders != fs::is_directory(actual, error)) {
    throw CompareInputError("cannot compare a file with a folder: " + expected + ", " + actual);
  }
  if (!folders) {
    return {compareFiles(fs::path(expected).filename().string(), expected, actual, options)};
  }
  const std::set<std::string> a = pngNames(expected), b = pngNames(actual);
  std::set<std::string> all = a;
  all.insert(b.begin(), b.end());
  std::vector<FileComparison> out;
  for (const std::string& name : all) {
    const std::string e = (fs::path(expected) / name).string();
    const std::string x = (fs::path(actual) / name).string();
    if (!a.count(name) || !b.count(name)) {
      FileComparison r;
      r.name = name;
      r.status = a.count(name) ? FileComparison::Status::kMissing : FileComparison::Status::kExtra;
      r.expectedPath = a.count(name) ? e : "";
      r.actualPath = b.count(name) ? x : "";
      out.push_back(std::move(r));
      continue;
    }
    out.push_back(compareFiles(name, e, x, options));
  }
  return out;
}

}  // namespace spp::compare
