#pragma once

#include <string>
#include <vector>

#include "compare/compare_files.h"

namespace spp::compare {

// An HTML page that shows, for every differing image, the expected, the
// actual and the difference side by side with their figures (as pytest-mpl's
// summary does for matplotlib users). The images are copied into a folder
// beside the page (PAGE_images/), so that the page can be kept or shipped
// as a CI artifact. Matching images are counted, not shown.
void writeHtmlReport(const std::string& path, const std::vector<FileComparison>& results,
                     const Thresholds& thresholds, const std::string& title);

}  // namespace spp::compare
