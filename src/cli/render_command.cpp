#include "cli/render_command.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/output_paths.h"
#include "output/io_error.h"
#include "output/progress.h"
#include "output/video_writer.h"
#include "pipeline/render_outputs.h"
#include "pipeline/run_folder.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"
#include "util/stop.h"
#include "util/warn.h"
#ifdef SPP_HAVE_MPI
#include "distributed/render.h"
#include "distributed/session.h"
#endif

namespace spp::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string scenePath;
  std::string output;
  std::optional<int> pngLevel;
  std::string video;
  bool noFrames = false;
  std::optional<double> still;
  std::optional<double> from;
  std::optional<double> to;
  std::string size;
  std::optional<double> fps;
  std::string quality;
  std::optional<int> crf;
  bool preview = false;
  bool force = false;
  bool resume = false;
  std::vector<std::string> sets;
};

// The shortest text that reads back to the same double ("500.4", not
// "500.39999999999998"): for overrides and the names of stills.
std::string number(double x) {
  char buffer[32];
  std::string s(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";  // a TOML float
  return s;
}

// A word of a command line as a POSIX shell reads it back.
std::string shellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+=.,/:@%") == std::string::npos)
    return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The command line as typed, to run again: with --resume (and without
// --force) it continues a stopped run, every option that decides the frames
// kept, so that the folder's mark matches.
std::string commandAgain(const RenderOptions& o, const std::string& folder, bool resume) {
  std::string line = "spp";
  for (const std::string& a : commandArguments())
    if (!resume || (a != "--force" && a != "--resume")) line += " " + a;
  if (resume && o.output.empty()) line += " -o " + shellWord(folder);
  return resume ? line + " --resume" : line;
}

// What a stopped render leaves, and the command that goes on from there.
std::string stoppedAt(std::int64_t done, std::int64_t total, const pipeline::RenderOutputs& outputs,
                      bool writing, const RenderOptions& o, const std::string& folder) {
  std::string where =
      "after " + std::to_string(done) + " of " + std::to_string(total) + " frames; ";
  if (outputs.directory.empty() || !writing)
    return where + "nothing was kept (files appear only once whole); run it again with: " +
           commandAgain(o, folder, false);
  return where + outputs.directory + " keeps the whole frames drawn" +
         (outputs.videoPath.empty() ? "" : " (the video is made again from the first frame)") +
         "; continue with: " + commandAgain(o, folder, true);
}

// A time given as an option, checked as a scene's times are.
double timeOption(const char* option, double t) {
  if (const auto problem = scene::rangeProblem(t, scene::kTimeSpan))
    throw scene::InputError({.origin = option}, "", *problem);
  return t;
}

// "--to 1e+06": the option as typed, for the errors of the key it sets.
std::string typed(const char* option, double value) {
  return std::string(option) + " " + number(value);
}

// --quality: a frame size and rate by name, for the everyday choices.
struct Quality {
  int width, height;
  double fps;
};

Quality qualityOf(const std::string& name) {
  if (name == "low") return {854, 480, 15};
  if (name == "medium") return {1280, 720, 30};
  if (name == "high") return {1920, 1080, 60};
  if (name == "4k") return {3840, 2160, 60};
  throw scene::InputError({.origin = "--quality"}, "",
                          "is low (854x480 at 15 frames/s), medium (1280x720 at 30), high "
                          "(1920x1080 at 60) or 4k (3840x2160 at 60), got \"" +
                              name + "\"");
}

// The options that stand for scene keys, as overrides after the --set ones.
std::vector<scene::Override> overridesOf(const RenderOptions& o) {
  std::vector<scene::Override> overrides = parseOverrides(o.sets);
  if (o.pngLevel) {
    if (*o.pngLevel < 0 || *o.pngLevel > 9) {
      throw scene::InputError({.origin = "--png-level"}, "",
                              "must be from 0 to 9, got " + std::to_string(*o.pngLevel));
    }
    overrides.push_back({"render.png_level", std::to_string(*o.pngLevel), "--png-level"});
  }
  if (!o.quality.empty() && o.size.empty()) {
    const Quality q = qualityOf(o.quality);
    overrides.push_back({"render.width", std::to_string(q.width), "--quality " + o.quality});
    overrides.push_back({"render.height", std::to_string(q.height), "--quality " + o.quality});
  }
  if (!o.quality.empty() && !o.fps) {
    overrides.push_back({"render.fps", number(qualityOf(o.quality).fps), "--quality " + o.quality});
  }
  if (!o.size.empty()) {
    const auto [w, h] = parseSize(o.size, "--size");
    overrides.push_back({"render.width", std::to_string(w), "--size " + o.size});
    overrides.push_back({"render.height", std::to_string(h), "--size " + o.size});
  }
  if (o.fps) {
    if (const auto problem = scene::rangeProblem(*o.fps, scene::kFps))
      throw scene::InputError({.origin = "--fps"}, "", *problem);
    overrides.push_back({"render.fps", number(*o.fps), typed("--fps", *o.fps)});
  }
  if (o.still) {
    // One frame at T: the transient ends at T and nothing follows it.
    overrides.push_back(
        {"time.transient", number(timeOption("--still", *o.still)), typed("--still", *o.still)});
    overrides.push_back({"time.duration", "0.0", typed("--still", *o.still)});
  }
  if (o.from || o.to) {
    if (!o.from || !o.to)
      throw scene::InputError({.origin = o.from ? "--from" : "--to"}, "",
                              "a time window needs both --from and --to");
    const double from = timeOption("--from", *o.from), to = timeOption("--to", *o.to);
    if (!(to >= from)) {
      throw scene::InputError({.origin = "--to"}, "",
                              "must be at least --from (" + number(from) + "), got " + number(to));
    }
    const std::string window = typed("--from", from) + " " + typed("--to", to);
    overrides.push_back({"time.transient", number(from), typed("--from", from)});
    overrides.push_back({"time.duration", number(to - from), window});
  }
  return overrides;
}

// A render folder's run.json stands for the scene.toml beside it.
std::string scenePathOf(const std::string& given) {
  const fs::path p(given);
  if (p.filename() == "run.json") return (p.parent_path() / pipeline::kRunScene).string();
  return given;
}

// The combinations of options that no option's own check sees.
void checkCombinations(const RenderOptions& o) {
  if (o.still && (o.from || o.to || !o.video.empty() || o.noFrames || o.resume || o.force)) {
    throw scene::InputError({.origin = "--still"}, "",
                            "renders one frame to one figure: it takes none of --from, --to, "
                            "--video, --no-frames, --resume, --force");
  }
  if (o.noFrames && o.video.empty())
    throw scene::InputError({.origin = "--no-frames"}, "",
                            "writes only the video: give --video FILE");
  if (!o.video.empty() && !output::videoFormatOf(o.video)) {
    throw scene::InputError(
        {.origin = "--video"}, "",
        "writes .mp4 (H.264), .webm (VP9) or .gif, by the extension; got " + o.video);
  }
  if (o.still && !o.output.empty()) {
    checkFigurePath(o.output);
  }
  if (o.crf) {
    const auto format = output::videoFormatOf(o.video);
    if (!format || *format == output::VideoFormat::kGif)
      throw scene::InputError({.origin = "--crf"}, "",
                              "sets the quality of an .mp4 (H.264) or .webm (VP9) --video");
    const int most = *format == output::VideoFormat::kMp4 ? 51 : 63;
    if (*o.crf < 0 || *o.crf > most)
      throw scene::InputError({.origin = "--crf"}, "",
                              std::string("must be from 0 (best) to ") + std::to_string(most) +
                                  (most == 51 ? " for H.264" : " for VP9") + ", got " +
                                  std::to_string(*o.crf));
  }
}

// --preview is a fast look: a quarter of the pixels, no antialiasing.
void preview(scene::RenderSettings& r) {
  r.width = std::max(scene::kMinImageSide, r.width / 2);
  r.height = std::max(scene::kMinImageSide, r.height / 2);
  r.antialias = render::Antialias::kNone;
}

scene::Scene sceneOf(const RenderOptions& o, const std::string& scenePath) {
  scene::Scene scene = scene::loadScene(scenePath, overridesOf(o));
  // After the overrides, so that a --size is halved too.
  if (o.preview) preview(scene.render);
  return scene;
}

pipeline::RenderOutputs outputsOf(const RenderOptions& o, const std::string& folder) {
  pipeline::RenderOutputs outputs;
  if (o.still) {
    outputs.stillPath = o.output.empty() ? folder + "-t" + number(*o.still) + ".png" : o.output;
    fs::create_directories(fs::path(outputs.stillPath).parent_path().empty()
                               ? fs::path(".")
                               : fs::path(outputs.stillPath).parent_path());
  } else {
    outputs.directory = o.noFrames ? "" : folder;
    outputs.videoPath = o.video;
    outputs.crf = o.crf;
  }
  outputs.policy = o.force    ? pipeline::FolderPolicy::kForce
                   : o.resume ? pipeline::FolderPolicy::kResume
                              : pipeline::FolderPolicy::kRefuseOthers;
  outputs.commandLine = commandLine();
  return outputs;
}

// The progress lines of a render, and how far it got: a stopped or failed
// render names the frames it left.
class RenderProgress {
 public:
  explicit RenderProgress(std::string folder) : folder_(std::move(folder)) {}
  void frame(std::int64_t k, std::int64_t n) {
    if (done_ == 0) transient_.finish();
    done_ = k, total_ = n;
    frames_.setTotal(static_cast<double>(n));
    frames_.update(static_cast<double>(k));
  }
  void started(const pipeline::RenderStart& start) {
    writing_ = true;
    reused_ = start.reused;
    if (start.reused) {
      if (!output::Progress::quiet())
        util::warn(folder_ + " holds this run already (" + std::to_string(start.resumedAt) +
                   " frames); nothing to draw");
    } else if (start.resumedAt > 0 && !output::Progress::quiet()) {
      util::warn("resuming at frame " + std::to_string(start.resumedAt) +
                 " (the frames before it are kept)");
    }
  }
  void time(double t, double until) {
    transient_.setTotal(until);
    transient_.update(t);
  }
  void finish() { frames_.finish(); }

  std::int64_t done() const { return done_; }
  std::int64_t total() const { return total_; }
  // Past the folder's checks: the folder may hold this run's frames.
  bool writing() const { return writing_; }
  bool reused() const { return reused_; }

 private:
  std::string folder_;
  output::Progress frames_{"render", 0.0, "frames"};
  output::Progress transient_{"render (before the first frame)", 0.0, "t"};
  std::int64_t done_ = 0, total_ = 0;
  bool writing_ = false;
  bool reused_ = false;
};

pipeline::RenderReport renderWith(const scene::Scene& scene, const pipeline::RenderOutputs& outputs,
                                  RenderProgress& progress) {
#ifdef SPP_HAVE_MPI
  // Under mpirun: one contiguous range of frames a rank (src/distributed).
  auto renderTo = distributed::active() ? distributed::render : pipeline::renderToOutputs;
#else
  auto renderTo = pipeline::renderToOutputs;
#endif
  return renderTo(
      scene, outputs, [&](std::int64_t k, std::int64_t n) { progress.frame(k, n); },
      [&](const pipeline::RenderStart& start) { progress.started(start); },
      [&](double t, double until) { progress.time(t, until); });
}

// A render stopped, or failed to write, with whole frames in the folder says
// how to continue it.
pipeline::RenderReport renderResumably(const scene::Scene& scene,
                                       const pipeline::RenderOutputs& outputs,
                                       const RenderOptions& o, const std::string& folder,
                                       bool& reused) {
  RenderProgress progress(outputs.directory);
  pipeline::RenderReport report;
  try {
    report = renderWith(scene, outputs, progress);
  } catch (const util::Stopped& e) {
    progress.finish();
    throw util::Stopped(e.signal(), stoppedAt(progress.done(), progress.total(), outputs,
                                              progress.writing(), o, folder));
  } catch (const output::IoError& e) {
    progress.finish();
    // ffmpeg, in the same process group, took the same Ctrl-C and closed its pipe.
    if (const int signal = util::stopSignal())
      throw util::Stopped(signal, stoppedAt(progress.done(), progress.total(), outputs,
                                            progress.writing(), o, folder));
    if (!progress.writing() || outputs.directory.empty()) throw;
    throw output::IoError(std::string(e.what()) + "; " + folder +
                          " keeps the whole frames drawn; once that is fixed, continue with: " +
                          commandAgain(o, folder, true));
  }
  progress.finish();
  reused = progress.reused();
  return report;
}

std::string wroteWhat(const pipeline::RenderOutputs& outputs, std::int64_t made) {
  if (!outputs.stillPath.empty()) return outputs.stillPath;
  std::string wrote;
  if (!outputs.directory.empty())
    wrote = std::to_string(made) + (made == 1 ? " frame" : " frames") +
            ", scene.toml and run.json to " + outputs.directory;
  if (!outputs.videoPath.empty()) wrote += (wrote.empty() ? "" : " and ") + outputs.videoPath;
  return wrote;
}

std::string rateOf(const scene::Scene& scene, const pipeline::RenderReport& report,
                   std::int64_t made) {
  // One frame has no rate worth the name.
  if (made <= 1) return "";
  char text[96];
  // The video's own rate first: the drawing rate is not the one it plays at.
  std::snprintf(text, sizeof text, " at %g frames/s; rendered at %.1f frames/s", scene.render.fps,
                report.framesPerSecond);
  std::string rate = text;
  if (report.prepassSeconds > 0) {
    // The fit camera and the portrait layouts simulate the run once before drawing.
    std::snprintf(text, sizeof text, ", of which %.2f s a first pass for the whole path",
                  report.prepassSeconds);
    rate += text;
  }
  return rate;
}

void printSummary(const scene::Scene& scene, const pipeline::RenderOutputs& outputs,
                  const pipeline::RenderReport& report) {
  const std::int64_t made = report.frames - report.resumedAt;
  std::printf("spp: wrote %s (%dx%d%s)\n", wroteWhat(outputs, made).c_str(), scene.render.width,
              scene.render.height, rateOf(scene, report, made).c_str());
}

int runRender(const RenderOptions& o) {
  checkCombinations(o);
  const std::string scenePath = scenePathOf(o.scenePath);
  const scene::Scene scene = sceneOf(o, scenePath);
  const std::string folder = o.output.empty() ? defaultOutputFolder(scenePath) : o.output;
  const pipeline::RenderOutputs outputs = outputsOf(o, folder);
  // Held until the run ends, however it ends: no second spp writes here meanwhile.
  const auto locks = lockOutputs({outputs.videoPath, outputs.stillPath}, outputs.directory);
  bool reused = false;
  const pipeline::RenderReport report = renderResumably(scene, outputs, o, folder, reused);
  if (output::Progress::quiet()) return util::kExitOk;
  if (!reused)
    printSummary(scene, outputs, report);
  else if (!outputs.videoPath.empty())
    std::printf("spp: wrote %s (%dx%d) from the %lld frames in %s\n", outputs.videoPath.c_str(),
                scene.render.width, scene.render.height, static_cast<long long>(report.frames),
                outputs.directory.c_str());
  return util::kExitOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "Simulate a scene and render it: PNG frames, a video, or one still");
  command
      ->add_option("SCENE", options->scenePath,
                   "Scene file (TOML), or a render folder's run.json to render it again")
      ->required();
  command
      ->add_option("-o,--output", options->output,
                   "Folder for frame_00000.png ..., scene.toml and run.json, made when missing "
                   "(default: out/ and the scene's path below scenes/, else out/ and its name); "
                   "with --still, the figure: PNG, PDF, SVG or EPS")
      ->type_name("DIR");
  command
      ->add_option("--video", options->video,
                   "Also a video through ffmpeg: .mp4 (H.264), .webm (VP9) or .gif, by extension")
      ->type_name("FILE");
  command->add_flag("--no-frames", options->noFrames, "Only the video: no PNG frames, no folder");
  command
      ->add_option("--still", options->still,
                   "Only the frame at time T, as -o FILE.png (or .pdf, .svg, .eps)")
      ->type_name("T");
  command->add_option("--from", options->from, "The first frame's time (with --to)")
      ->type_name("T");
  command->add_option("--to", options->to, "The last frame's time (with --from)")->type_name("T");
  command->add_option("--size", options->size, "Frame size (render.width, render.height; 1280x720)")
      ->type_name("WxH");
  command->add_option("--fps", options->fps, "Frames per second of video (render.fps; 30)")
      ->type_name("N");
  command
      ->add_option("--quality", options->quality,
                   "low (854x480 at 15 frames/s), medium (1280x720 at 30), high (1920x1080 at "
                   "60) or 4k (3840x2160 at 60); --size and --fps win over it")
      ->type_name("NAME");
  command
      ->add_option("--crf", options->crf,
                   "The video's constant quality, lower is better: 0-51 for .mp4 (23), 0-63 for "
                   ".webm (33)")
      ->type_name("N");
  command->add_flag("--preview", options->preview,
                    "A fast look: half the width and height, no antialiasing");
  command
      ->add_option("--png-level", options->pngLevel,
                   "zlib compression level of the PNGs, 0-9 (render.png_level; 1)")
      ->type_name("N");
  auto* force = command->add_flag(
      "--force", options->force,
      "Start over in a folder that holds another scene's run or an incomplete one");
  command
      ->add_flag("--resume", options->resume,
                 "Continue an interrupted render of the same scene and settings: keep its whole "
                 "frames, check the last by drawing it again, render the rest")
      ->excludes(force);
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "Frame k shows t = transient + k * speed / fps, up to transient + duration. run.json is "
      "written last, and only for a complete run.",
      "commands.md#render"));
  command->callback([&action, options] { action = [options] { return runRender(*options); }; });
}

}  // namespace spp::cli
