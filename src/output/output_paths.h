#pragma once

#include <string>

namespace spp::output {

// Readies `path` for a file, before any work: its missing folders are made
// (every output of spp's, docs/outputs.md), the folder must be writable, and
// the path neither a folder nor a file that cannot be replaced. Throws
// IoError saying which (exit code 1).
void checkOutputFile(const std::string& path);

}  // namespace spp::output
