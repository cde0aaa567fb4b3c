#pragma once

#include <string>

namespace spp::output {

// Checks, before any work, that a file can be written at `path`: its folder
// exists and is writable, and the path is not a folder nor a file that cannot
// be replaced. Throws IoError saying which (exit code 1).
void checkOutputFile(const std::string& path);

}  // namespace spp::output
