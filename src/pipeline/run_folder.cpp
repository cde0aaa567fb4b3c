#include "pipeline/run_folder.h"

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scene/input_error.h"
#include "scene/resolved_scene.h"
#include "scene/scene_loader.h"

namespace spp::pipeline {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// frame_NNNNN.png (five digits or more): its index, or -1.
std::int64_t frameIndex(const std::string& file) {
  if (!file.starts_with("frame_") || !file.ends_with(".png")) return -1;
  const std::string digits = file.substr(6, file.size() - 10);
  if (digits.size() < 5 || digits.size() > 12 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(digits);
}

// The scene line of a run.json that spp wrote: `  "scene": {...},`.
std::string sceneOfRunJson(const std::string& json) {
  const std::string key = "\n  \"scene\": ";
  const std::size_t at = json.find(key);
  if (at == std::string::npos) return "";
  std::size_t end = json.find('\n', at + key.size());
  std::string line = json.substr(at + key.size(), end - at - key.size());
  if (!line.empty() && line.back() == ',') line.pop_back();
  return line;
}

bool processAlive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

RunFolder RunFolder::inspect(const std::string& path) {
  RunFolder f;
  f.path = path;
  std::error_code error;
  if (!fs::is_directory(path, error)) return f;
  std::set<std::int64_t> frames;
  for (const auto& entry : fs::directory_iterator(path, error)) {
    const std::int64_t k = frameIndex(entry.path().filename().string());
    if (k >= 0) frames.insert(k);
  }
  f.hasFrames = !frames.empty();
  while (frames.count(f.firstMissingFrame)) ++f.firstMissingFrame;
  if (fs::exists(fs::path(path) / "run.json", error)) {
    f.complete = true;
    f.completeScene = sceneOfRunJson(readText(fs::path(path) / "run.json"));
    if (fs::exists(fs::path(path) / kRunScene, error))
      f.completeSceneToml = readText(fs::path(path) / kRunScene);
  }
  if (fs::exists(fs::path(path) / kIncompleteMark, error)) {
    f.interrupted = true;
    f.interruptedScene = readText(fs::path(path) / kIncompleteMark);
  }
  return f;
}

bool sameResolvedScene(const std::string& storedToml, const std::string& sceneToml) {
  try {
    return scene::resolvedSceneToml(scene::parseScene(storedToml, kRunScene)) == sceneToml;
  } catch (const scene::InputError&) {
    return false;  // written by a version with keys this one does not know
  }
}

int removeStaleTemporaries(const std::string& directory) {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    // AtomicFile's NAME.part-PID, and a video's .part-PID-NAME.
    std::size_t at = name.rfind(".part-");
    std::string digits;
    if (at != std::string::npos) digits = name.substr(at + 6);
    if (name.starts_with(".part-")) digits = name.substr(6, name.find('-', 6) - 6);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (processAlive(std::stol(digits))) continue;
    if (fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

void clearRun(const std::string& directory) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (frameIndex(name) >= 0 || name == "run.json" || name == kIncompleteMark || name == kRunScene)
      fs::remove(entry.path(), error);
  }
}

}  // namespace spp::pipeline
