#include "cli/render_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "output/io_error.h"
#include "output/progress.h"
#include "pipeline/render_outputs.h"
#include "scene/input_error.h"
#include "scene/scene_loader.h"
#include "util/stop.h"

namespace spp::cli {
namespace {

struct RenderOptions {
  std::string scenePath;
  std::string directory;
  std::optional<int> pngLevel;
  std::string video;
  bool force = false;
  bool resume = false;
  std::vector<std::string> sets;
};

std::string stoppedAt(std::int64_t done, std::int64_t total, const std::string& directory,
                      const std::string& resume) {
  return "after " + std::to_string(done) + " of " + std::to_string(total) + " frames; " +
         directory + " holds whole frames only; continue with: " + resume;
}

int runRender(const RenderOptions& o) {
  std::vector<scene::Override> overrides = parseOverrides(o.sets);
  if (o.pngLevel) {
    if (*o.pngLevel < 0 || *o.pngLevel > 9) {
      throw scene::InputError({"--png-level", 0, 0}, "",
                              "must be from 0 to 9, got " + std::to_string(*o.pngLevel));
    }
    overrides.push_back({"render.png_level", std::to_string(*o.pngLevel)});
  }
  const scene::Scene scene = scene::loadScene(o.scenePath, overrides);
  const std::string directory = o.directory.empty()
                                    ? "out/" + std::filesystem::path(o.scenePath).stem().string()
                                    : o.directory;
  const pipeline::FolderPolicy policy = o.force    ? pipeline::FolderPolicy::kForce
                                        : o.resume ? pipeline::FolderPolicy::kResume
                                                   : pipeline::FolderPolicy::kRefuseOthers;
  output::Progress progress("render", 0.0, "frames");
  std::int64_t done = 0, total = 0;
  bool writing = false;
  const std::string resume = "spp render " + o.scenePath + " -o " + directory + " --resume";
  pipeline::RenderReport report;
  try {
    report = pipeline::renderToOutputs(
        scene, {directory, o.video, policy, commandLine()},
        [&](std::int64_t k, std::int64_t n) {
          done = k, total = n;
          progress.setTotal(static_cast<double>(n));
          progress.update(static_cast<double>(k));
        },
        [&](const pipeline::RenderStart& start) {
          writing = true;
          if (start.resumedAt > 0) {
            std::fprintf(stderr, "spp: resuming at frame %lld (the frames before it are kept)\n",
                         static_cast<long long>(start.resumedAt));
          }
        });
  } catch (const util::Stopped& e) {
    progress.finish();
    throw util::Stopped(e.signal(), stoppedAt(done, total, directory, resume));
  } catch (const output::IoError& e) {
    progress.finish();
    // ffmpeg, in the same process group, took the same Ctrl-C and closed its pipe.
    if (const int signal = util::stopSignal())
      throw util::Stopped(signal, stoppedAt(done, total, directory, resume));
    if (!writing) throw;
    throw output::IoError(std::string(e.what()) + "; " + directory +
                          " holds whole frames only; once that is fixed, continue with: " + resume);
  }
  progress.finish();
  char prepass[64] = "";
  if (report.prepassSeconds > 0) {
    // The fit camera and the portrait layouts simulate the run once before drawing.
    std::snprintf(prepass, sizeof prepass, ", of which %.2f s a first pass for the whole path",
                  report.prepassSeconds);
  }
  std::printf("spp: wrote %lld frame%s and run.json to %s%s (%dx%d, %.1f frames/s%s)\n",
              static_cast<long long>(report.frames - report.resumedAt),
              report.frames - report.resumedAt == 1 ? "" : "s", directory.c_str(),
              o.video.empty() ? "" : (" and " + o.video).c_str(), scene.render.width,
              scene.render.height, report.framesPerSecond, prepass);
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "Simulate a scene and render it as a PNG frame sequence (offscreen, OSMesa)");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command
      ->add_option("-o,--output", options->directory,
                   "Folder for frame_00000.png ... and run.json (default out/SCENE-NAME)")
      ->type_name("DIR");
  command
      ->add_option("--png-level", options->pngLevel,
                   "zlib compression level of the PNGs, 0-9 (render.png_level; default 1)")
      ->type_name("N");
  command
      ->add_option("--video", options->video,
                   "Also encode the frames as an H.264 video (needs the ffmpeg program)")
      ->type_name("FILE.mp4");
  auto* force = command->add_flag(
      "--force", options->force,
      "Start over in a folder that holds another scene's run or an incomplete one");
  command
      ->add_flag("--resume", options->resume,
                 "Continue an interrupted render of the same scene and settings: keep its whole "
                 "frames, check the last by drawing it again, render the rest")
      ->excludes(force);
  addOverrideOption(*command, options->sets);
  command->footer(
      "Frames show t = transient + k * speed / fps up to transient + duration ([render] keys "
      "fps, speed). Exit codes: 0 ok, 2 invalid input, 3 numerical failure, 1 I/O or GL failure.");
  command->callback([&action, options] { action = [options] { return runRender(*options); }; });
}

}  // namespace spp::cli
