#pragma once

#include <string>
#include <vector>

#include "output/output_lock.h"

namespace spp::cli {

// The default output folder of a scene, such that two scenes in different
// places rarely share one: the scene's path below the last `scenes/` folder
// of its path (scenes/gravity/zigzag1.toml: out/gravity/zigzag1); for any
// other scene its name alone (/home/me/work/mycircle.toml: out/mycircle);
// for a render folder's run.json or scene.toml, that folder itself
// (../frames/run.json: ../frames), where the same run renders to the same
// bytes.
std::string defaultOutputFolder(const std::string& scenePath);

// The locks of a command's outputs, taken before any work and held until it
// ends: each file readied first (output::checkOutputFile: its folders made),
// and the frame folder when there is one (its lock beside it, .NAME.spp-lock,
// so that a run refused before its first frame leaves no folder). "-"
// (standard output) takes none.
// Under mpirun only the first rank holds them, for all.
std::vector<output::OutputLock> lockOutputs(const std::vector<std::string>& files,
                                            const std::string& folder = "");

}  // namespace spp::cli
