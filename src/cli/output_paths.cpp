#include "cli/output_paths.h"

#include <filesystem>

#include "cli/command.h"
#include "output/io_error.h"
#include "output/output_paths.h"
#include "pipeline/run_folder.h"
#ifdef SPP_HAVE_MPI
#include "distributed/session.h"
#endif

namespace spp::cli {

std::string defaultOutputFolder(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code error;
  // A render folder's files stand for the run in it: it renders again there.
  const fs::path given(scenePath);
  const fs::path folder = given.parent_path().empty() ? fs::path(".") : given.parent_path();
  const std::string name = given.filename().string();
  if ((name == "run.json" || name == pipeline::kRunScene) &&
      (fs::exists(folder / "run.json", error) ||
       fs::exists(folder / pipeline::kIncompleteMark, error)))
    return folder.string();
  fs::path p = fs::absolute(given, error).lexically_normal();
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
  return (fs::path("out") / (found ? below : p.filename())).string();
}

std::vector<output::OutputLock> lockOutputs(const std::vector<std::string>& files,
                                            const std::string& folder) {
  std::vector<output::OutputLock> locks;
#ifdef SPP_HAVE_MPI
  if (distributed::active() && !distributed::isRoot()) return locks;
#endif
  if (!folder.empty()) {
    // Beside the folder where it has a name: a run that fails before its
    // first frame leaves no folder behind.
    const std::filesystem::path p = std::filesystem::path(folder).lexically_normal();
    const std::string name = (p.has_filename() ? p : p.parent_path()).filename().string();
    if (name.empty() || name == "." || name == "..") {
      locks.push_back(output::OutputLock::forFolder(folder, commandLine()));
    } else {
      const std::string named = (p.has_filename() ? p : p.parent_path()).string();
      std::error_code error;
      std::filesystem::create_directories(std::filesystem::path(named).parent_path(), error);
      try {
        locks.push_back(output::OutputLock::forFile(named, commandLine()));
      } catch (const output::OutputBusy&) {
        throw;
      } catch (const output::IoError&) {
        // A folder that takes files below a parent that does not (-o /data
        // in a container): the lock inside it, the same for every run.
        if (!std::filesystem::is_directory(folder, error)) throw;
        locks.push_back(output::OutputLock::forFolder(folder, commandLine()));
      }
    }
  }
  for (const std::string& file : files) {
    if (file.empty() || file == "-") continue;
    output::checkOutputFile(file);
    locks.push_back(output::OutputLock::forFile(file, commandLine()));
  }
  return locks;
}

}  // namespace spp::cli
