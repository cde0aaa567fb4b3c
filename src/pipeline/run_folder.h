#pragma once

#include <cstdint>
#include <string>

// The output folder of `spp render` and what it holds. run.json is written
// last and only for a complete run: it is the mark of completion. While a run
// is going on (or after it was stopped) the folder holds .spp-incomplete.toml,
// the run's scene with every value resolved, so that --resume can tell
// whether an interrupted run is this scene's.
namespace spp::pipeline {

inline constexpr const char* kIncompleteMark = ".spp-incomplete.toml";
// Written with run.json: the run's scene, resolved, as a scene file.
inline constexpr const char* kRunScene = "scene.toml";

struct RunFolder {
  std::string path;
  bool hasFrames = false;              // frame_NNNNN.png files
  bool complete = false;               // run.json
  std::string completeScene;           // run.json's scene, as JSON
  std::string completeSceneToml;       // scene.toml beside it, where there is one
  bool interrupted = false;            // the incomplete mark
  std::string interruptedScene;        // its scene, as TOML
  std::int64_t firstMissingFrame = 0;  // frames 0 .. this - 1 are all there

  static RunFolder inspect(const std::string& path);
};

// Whether a scene file that spp wrote into a run folder (the incomplete mark,
// scene.toml) holds the run whose resolved scene is `sceneToml`. Compared by
// value: the stored file is read back with today's keys and defaults, so a
// key that an older spp did not write reads as its default and the folder
// outlives a version that only added a parameter.
bool sameResolvedScene(const std::string& storedToml, const std::string& sceneToml);

// What a render may do with a folder that already holds a run.
enum class FolderPolicy {
  kRefuseOthers,  // the default: refuse another scene's run or an interrupted one
  kForce,         // start over
  kResume,        // continue an interrupted run of the same scene
};

// Removes the temporary files (NAME.part-PID) that a process no longer alive
// left in the folder; returns how many.
int removeStaleTemporaries(const std::string& directory);

// Removes the frames, run.json and the incomplete mark; other files stay.
void clearRun(const std::string& directory);

}  // namespace spp::pipeline
