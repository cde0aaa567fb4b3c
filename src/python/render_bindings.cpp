#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>

#include "output/frame_sink.h"
#include "output/output_paths.h"
#include "pipeline/frame_timing.h"
#include "pipeline/panel_figure.h"
#include "pipeline/portrait_figure.h"
#include "pipeline/render_outputs.h"
#include "pipeline/run_limits.h"
#include "python/bindings.h"
#include "python/interruptible.h"
#include "python/scene_handle.h"
#include "scene/figure_file.h"
#include "scene/figure_length.h"
#include "scene/input_error.h"

// render_still, render and portrait: what `spp render --still`, `spp render`
// and `spp portrait` draw, the still kept in memory instead of a PNG.
namespace spp::python {
namespace {

// The first frame as RGB, top row first: the pixels StillImageWriter hands
// to libpng (which drops the alpha byte and reverses the rows).
class MemoryStill : public output::FrameSink {
 public:
  MemoryStill(int width, int height) : width_(width), height_(height) {}
  void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) override {
    if (index != 0) return;
    const auto w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
    rgb_.resize(w * h * 3);
    for (std::size_t row = 0; row < h; ++row) {
      const std::uint8_t* from = rgbaBottomUp.data() + (h - 1 - row) * w * 4;
      std::uint8_t* to = rgb_.data() + row * w * 3;
      for (std::size_t x = 0; x < w; ++x) std::memcpy(to + 3 * x, from + 4 * x, 3);
    }
  }
  void finish() override {}
  void discard() override { rgb_.clear(); }
  std::vector<std::uint8_t>& pixels() { return rgb_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

py::array_t<std::uint8_t> renderStill(const SceneHandle& h, const py::object& progress) {
  pipeline::FrameTiming::of(h.scene);  // the frame count's checks, as the command makes them
  const scene::RenderSettings& r = h.scene.render;
  auto still = std::make_unique<MemoryStill>(r.width, r.height);
  runInterruptibly(progress, [&](const Report& report) {
    pipeline::renderScene(
        h.scene, {still.get()},
        [&](std::int64_t k, std::int64_t n) { report(double(k), double(n)); },
        [&](double t, double until) { report(t, until); });
  });
  // The pixels stay where the renderer's sink put them; the array owns them.
  auto* pixels = new std::vector<std::uint8_t>(std::move(still->pixels()));
  const py::capsule owner(pixels,
                          [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  const auto w = static_cast<py::ssize_t>(r.width), hgt = static_cast<py::ssize_t>(r.height);
  return py::array_t<std::uint8_t>({hgt, w, py::ssize_t{3}},
                                   {w * 3, py::ssize_t{3}, py::ssize_t{1}}, pixels->data(), owner);
}

py::dict render(const SceneHandle& h, const std::string& directory, const std::string& video,
                bool force, bool resume, const std::string& commandLine,
                const py::object& progress) {
  pipeline::RenderOutputs outputs;
  outputs.directory = directory;
  outputs.videoPath = video;
  outputs.policy = force    ? pipeline::FolderPolicy::kForce
                   : resume ? pipeline::FolderPolicy::kResume
                            : pipeline::FolderPolicy::kRefuseOthers;
  outputs.commandLine = commandLine;
  pipeline::RenderReport report;
  runInterruptibly(progress, [&](const Report& tell) {
    report = pipeline::renderToOutputs(
        h.scene, outputs, [&](std::int64_t k, std::int64_t n) { tell(double(k), double(n)); }, {},
        [&](double t, double until) { tell(t, until); });
  });
  py::dict out;
  out["frames"] = report.frames;
  out["resumed_at"] = report.resumedAt;
  out["seconds"] = report.seconds;
  out["frames_per_second"] = report.framesPerSecond;
  out["renderer"] = report.renderer;
  return out;
}

// A side as `spp portrait --width` takes it ("8.6cm", "1400"); empty: not given.
std::optional<scene::FigureLength> sideOf(const std::string& text, const char* name) {
  if (text.empty()) return std::nullopt;
  std::string why;
  std::optional<scene::FigureLength> side = scene::parseFigureLength(text, why);
  if (!side) throw scene::InputError({.origin = name}, "", why);
  return side;
}

void portrait(const std::vector<SceneHandle>& scenes, const std::string& path,
              const std::string& width, const std::string& height, int dpi, double scale,
              const py::object& progress) {
  std::vector<scene::Scene> described;
  for (const SceneHandle& h : scenes) {
    pipeline::checkPortrait(h.scene);
    described.push_back(h.scene);
  }
  pipeline::FigureSizeRequest request{.width = described.front().portrait.width,
                                      .height = described.front().portrait.height,
                                      .dpi = dpi,
                                      .scale = scale};
  if (!width.empty() || !height.empty()) {
    request.width = sideOf(width, "width");
    request.height = sideOf(height, "height");
  }
  std::string why;
  const std::optional<pipeline::FigureSize> size =
      pipeline::resolveFigureSize(request, pipeline::portraitShape(described.size()), why);
  if (!size) throw scene::InputError({.origin = "size"}, "", why);
  output::checkOutputFile(path);
  runInterruptibly(progress,
                   [&](const Report&) { pipeline::writePortraitFigure(described, path, *size); });
}

void figure(const std::string& file, const std::string& path, const std::string& width,
            const std::string& height, int dpi, double scale, const py::object& progress) {
  const scene::FigureFile figureFile = scene::loadFigureFile(file);
  const pipeline::FigureSizeRequest request{.width = sideOf(width, "width"),
                                            .height = sideOf(height, "height"),
                                            .dpi = dpi,
                                            .scale = scale};
  output::checkOutputFile(path);
  runInterruptibly(progress, [&](const Report& tell) {
    pipeline::writePanelFigure(figureFile, request, path,
                               [&](int done, int total) { tell(double(done), double(total)); });
  });
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("render_still", &renderStill, py::arg("scene"), py::arg("progress"));
  m.def("render", &render, py::arg("scene"), py::arg("directory"), py::arg("video"),
        py::arg("force"), py::arg("resume"), py::arg("command_line"), py::arg("progress"));
  m.def("portrait", &portrait, py::arg("scenes"), py::arg("path"), py::arg("width"),
        py::arg("height"), py::arg("dpi"), py::arg("scale"), py::arg("progress"));
  m.def("figure", &figure, py::arg("file"), py::arg("path"), py::arg("width"), py::arg("height"),
        py::arg("dpi"), py::arg("scale"), py::arg("progress"));
}

}  // namespace spp::python
