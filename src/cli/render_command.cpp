#include "cli/render_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "output/progress.h"
#include "pipeline/render_outputs.h"
#include "scene/input_error.h"
#include "scene/scene_loader.h"

namespace spp::cli {
namespace {

struct RenderOptions {
  std::string scenePath;
  std::string directory;
  std::optional<int> pngLevel;
  std::string video;
  std::vector<std::string> sets;
};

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
  output::Progress progress("render", 0.0, "frames");
  const pipeline::RenderReport report = pipeline::renderToOutputs(
      scene, {directory, o.video}, [&](std::int64_t done, std::int64_t total) {
        progress.setTotal(static_cast<double>(total));
        progress.update(static_cast<double>(done));
      });
  progress.finish();
  char prepass[64] = "";
  if (report.prepassSeconds > 0) {
    // The fit camera and the portrait layouts simulate the run once before drawing.
    std::snprintf(prepass, sizeof prepass, ", of which %.2f s a first pass for the whole path",
                  report.prepassSeconds);
  }
  std::printf("spp: wrote %lld frames and run.json to %s%s (%dx%d, %.1f frames/s%s)\n",
              static_cast<long long>(report.frames), directory.c_str(),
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
  addOverrideOption(*command, options->sets);
  command->footer(
      "Frames show t = transient + k * speed / fps up to transient + duration ([render] keys "
      "fps, speed). Exit codes: 0 ok, 2 invalid input, 3 numerical failure, 1 I/O or GL failure.");
  command->callback([&action, options] { action = [options] { return runRender(*options); }; });
}

}  // namespace spp::cli
