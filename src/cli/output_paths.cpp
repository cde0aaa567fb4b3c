#include "cli/output_paths.h"

#include <filesystem>

namespace spp::cli {

std::string defaultOutputFolder(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path p = fs::absolute(fs::path(scenePath), error).lexically_normal();
  p.replace_extension();
  // Below the last scenes/ folder, if there is one.
  fs::path below;
  bool found = false;
  for (const fs::path& part : p) {
    if (part == "scenes") {
      below.clear();
      found = true;
      continue;
    }
    below /= part;
  }
  const fs::path relative = found ? below : p.relative_path();
  return (fs::path("out") / relative).string();
}

}  // namespace spp::cli
