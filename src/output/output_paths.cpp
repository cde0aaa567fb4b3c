#include "output/output_paths.h"

#include <unistd.h>

#include <filesystem>

#include "output/io_error.h"

namespace spp::output {

void checkOutputFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path p(path);
  if (fs::is_directory(p, error)) throw IoError("cannot write " + path + ": it is a folder");
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  // One policy for every output: its missing folders are made (docs/outputs.md).
  fs::create_directories(folder, error);
  if (!fs::is_directory(folder, error))
    throw IoError("cannot write " + path + ": cannot make the folder " + folder.string() +
                  (error ? ": " + error.message() : std::string()));
  // The file is written beside its final name and renamed: the folder must
  // take new files, and an existing file must be replaceable.
  if (::access(folder.c_str(), W_OK) != 0)
    throw IoError("cannot write " + path + ": the folder " + folder.string() + " is not writable");
  if (fs::exists(p, error) && !fs::is_other(p, error) && ::access(p.c_str(), W_OK) != 0)
    throw IoError("cannot write " + path + ": the file is read-only");
}

}  // namespace spp::output
