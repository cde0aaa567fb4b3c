#include "compare/compare_report.h"

#include <cstdio>
#include <filesystem>

#include "output/atomic_file.h"
#include "output/io_error.h"
#include "util/markup_escape.h"

namespace spp::compare {
namespace {

namespace fs = std::filesystem;

// Copies an image into the page's folder; returns its path relative to the page.
std::string copied(const std::string& source, const fs::path& folder, const std::string& name) {
  std::error_code error;
  if (source.empty() || !fs::exists(source, error)) return "";
  fs::create_directories(folder, error);
  fs::copy_file(source, folder / name, fs::copy_options::overwrite_existing, error);
  if (error) throw output::IoError("cannot copy " + source + " for the report: " + error.message());
  return (folder.filename() / name).string();
}

std::string cell(const std::string& src, const char* caption) {
  if (src.empty()) return "<td class=none>none</td>";
  return "<td><a href=\"" + util::markupEscaped(src) + "\"><img src=\"" + util::markupEscaped(src) + "\"></a><br>" +
         caption + "</td>";
}

}  // namespace

void writeHtmlReport(const std::string& path, const std::vector<FileComparison>& results,
                     const Thresholds& thresholds, const std::string& title) {
  const fs::path page(path);
  const fs::path folder = page.parent_path() / (page.stem().string() + "_images");
  std::size_t same = 0;
  std::string rows;
  for (const FileComparison& r : results) {
    if (r.status == FileComparison::Status::kSame) {
      ++same;
      continue;
    }
    const std::string stem = fs::path(r.name).stem().string();
    rows += "<h2>" + util::markupEscaped(r.name) + "</h2>\n<p>" + util::markupEscaped(r.describe()) + "</p>\n<table><tr>" +
            cell(copied(r.expectedPath, folder, stem + ".expected.png"), "expected") +
            cell(copied(r.actualPath, folder, stem + ".actual.png"), "actual") +
            cell(copied(r.diffPath, folder, stem + ".diff.png"), "difference") + "</tr></table>\n";
  }
  char criteria[200];
  std::snprintf(criteria, sizeof criteria,
                "A pixel differs when a colour channel differs by more than %d of 255; images "
                "match when at most %.4g %% of their pixels differ and the rms difference is at "
                "most %.3g.",
                thresholds.maxDiff, 100.0 * thresholds.fraction, thresholds.rms);
  const std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + util::markupEscaped(title) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}img{max-width:32vw;"
      "border:1px solid #ccc;image-rendering:pixelated}td{vertical-align:top;text-align:center;"
      "padding:4px}td.none{color:#999}</style></head><body>\n<h1>" +
      util::markupEscaped(title) + "</h1>\n<p>" + std::to_string(results.size() - same) + " of " +
      std::to_string(results.size()) + " images differ. " + criteria + "</p>\n" + rows +
      "</body></html>\n";
  output::AtomicFile file(path);
  std::fwrite(html.data(), 1, html.size(), file.handle());
  file.commit();
}

}  // namespace spp::compare
