#include "pipeline/panel_figure.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "frame/palette.h"
#include "frame/phase_diagram.h"
#include "frame/phase_portrait.h"
#include "frame/trace_figure.h"
#include "pipeline/computed_lines.h"
#include "pipeline/followed_lines.h"
#include "pipeline/description_sink.h"
#include "pipeline/diagram_figure.h"
#include "pipeline/portrait_figure.h"
#include "pipeline/render_run.h"
#include "pipeline/sweep_run.h"
#include "pipeline/trace_figure.h"
#include "scene/input_error.h"
#include "scene/scene_loader.h"
#include "scene/sweep.h"
#include "util/warn.h"

namespace spp::pipeline {
namespace {

using scene::PanelKind;

// A panel's height over its width where nothing else decides it (a trace
// follows its path): the plot, its axes and a legend row or two.
double heightOverWidth(PanelKind kind) {
  switch (kind) {
    case PanelKind::kPortrait:
      return 0.72;
    case PanelKind::kDiagram:
      return 0.95;
    case PanelKind::kScan:
      return 0.82;
    case PanelKind::kFrame:
      return 9.0 / 16.0;
    case PanelKind::kTrace:
      return 1.0;
  }
  return 0.8;
}

// The frame of a scene at time `at` (an animation frame, as `spp render
// --still` draws it), at the panel's size in pixels.
class FrameCapture final : public DescriptionSink {
 public:
  void describe(std::int64_t, const frame::Frame& f) override { frame = f; }
  void write(std::int64_t, const std::vector<std::uint8_t>&) override {}
  void finish() override {}
  void discard() override {}
  std::optional<frame::Frame> frame;
};

frame::Frame stillFrame(const std::string& scenePath, double at, int width, int height) {
  auto number = [](double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    std::string s = text;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  };
  const scene::Scene s = scene::loadScene(scenePath, {{"time.transient", number(at)},
                                                      {"time.duration", "0.0"},
                                                      {"render.width", std::to_string(width)},
                                                      {"render.height", std::to_string(height)}});
  FrameCapture capture;
  renderScene(s, {&capture}, {});
  if (!capture.frame)
    throw scene::InputError({.origin = scenePath}, "", "no frame at t = " + number(at));
  return *capture.frame;
}

// An animation frame moved into the panel's rectangle.
void placeFrame(frame::Frame inner, const frame::PixelRect& rect, frame::Frame& out) {
  for (frame::View& v : inner.views) {
    v.camera.viewport.x += rect.x;
    v.camera.viewport.y += rect.y;
    out.views.push_back(std::move(v));
  }
  // The frame's own background behind it, as the still has it.
  frame::View back;
  back.camera.viewport = rect;
  back.camera.pixelsPerUnit = 1;
  back.camera.center = {0, 0};
  back.shapes.emplace_back(frame::Box{{-0.5 * rect.width, -0.5 * rect.height},
                                      {0.5 * rect.width, 0.5 * rect.height},
                                      inner.background});
  out.views.insert(out.views.end() - static_cast<std::ptrdiff_t>(inner.views.size()),
                   std::move(back));
  for (frame::Label& l : inner.labels) {
    l.position += frame::Vec2(rect.x, rect.y);
    out.labels.push_back(std::move(l));
  }
}

// What a panel shows, computed before the layout (a trace's height follows
// its path).
struct Content {
  std::variant<frame::PhasePortrait, frame::PhaseDiagram, frame::TraceFigure, std::monostate> plot;
};

Content compute(const scene::Panel& p) {
  switch (p.kind) {
    case PanelKind::kPortrait: {
      frame::PhasePortrait portrait = scenePortrait(scene::loadScene(p.path));
      portrait.title.clear();
      return {portrait};
    }
    case PanelKind::kTrace: {
      const scene::Scene s = scene::loadScene(p.path);
      const auto [from, to] = traceWindow(s, {.from = p.from, .to = p.to});
      frame::TraceFigure t = sceneTrace(s, from, to);
      t.title.clear();
      t.parameterLine = false;
      return {t};
    }
    case PanelKind::kDiagram:
    case PanelKind::kScan: {
      const scene::Sweep sweep = scene::loadSweep(p.path);
      if (sweep.isScan() != (p.kind == PanelKind::kScan)) {
        throw scene::InputError(p.location, "kind",
                                p.path + (sweep.isScan() ? " is a scan (no y axis): kind = \"scan\""
                                                         : " has two axes: kind = \"diagram\""));
      }
      if (sweep.isScan()) {
        frame::PhaseDiagram d = describeScan(sweep, runScan(sweep, {}, {}));
        d.title.clear();
        return {d};
      }
      const std::vector<SweepPoint> points = runSweep(sweep, {}, {});
      std::vector<frame::DiagramLine> lines = analyticLines(sweep);
      for (frame::DiagramLine& l : computedLines(sweep, 0)) lines.push_back(std::move(l));
      std::vector<std::string> ends;
      for (frame::DiagramLine& l : followedLines(sweep, &ends)) lines.push_back(std::move(l));
      for (const std::string& end : ends) util::warn(end);
      frame::PhaseDiagram d = describeDiagram(sweep, points, lines);
      d.title.clear();
      return {d};
    }
    case PanelKind::kFrame:
      return {std::monostate{}};
  }
  return {std::monostate{}};
}

std::string letter(std::size_t i) { return std::string("(") + static_cast<char>('a' + i) + ")"; }

}  // namespace

FigureSize writePanelFigure(const scene::FigureFile& file, const FigureSizeRequest& request,
                            const std::string& path, const std::function<void(int, int)>& onPanel) {
  const int n = static_cast<int>(file.panels.size());
  const int cols = file.columns, rows = (n + cols - 1) / cols;
  std::vector<Content> contents;
  for (int i = 0; i < n; ++i) {
    contents.push_back(compute(file.panels[static_cast<std::size_t>(i)]));
    if (onPanel) onPanel(i + 1, n);
  }

  // The width: asked for, else the column or the page. The height: asked
  // for, else each row as tall as its tallest panel wants.
  FigureSizeRequest r = request;
  if (!r.width && !r.height) {
    r.width = file.width;
    r.height = file.height;
  }
  if (!r.width && !(r.height && !r.height->physical)) {
    const double pt = cols > 1 ? scene::kPageWidthPt : scene::kColumnWidthPt;
    r.width = scene::FigureLength::points(pt, cols > 1 ? "17.8cm" : "8.6cm");
  }
  const FigureType type;
  std::string why;
  // A first size with rows of the default shape, to know the cells' width.
  std::optional<FigureSize> size =
      resolveFigureSize(r, {.heightOverWidth = 0.8 * rows / cols}, why);
  if (!size) throw scene::InputError({.origin = file.path}, "width", why);
  const frame::Typesetting t = type.at(*size);
  const double cellW = static_cast<double>(size->width) / cols;
  std::vector<double> rowHeight(static_cast<std::size_t>(rows), 0.0);
  for (int i = 0; i < n; ++i) {
    const scene::Panel& p = file.panels[static_cast<std::size_t>(i)];
    double h = cellW * heightOverWidth(p.kind);
    if (const auto* trace =
            std::get_if<frame::TraceFigure>(&contents[static_cast<std::size_t>(i)].plot))
      h = frame::traceFigureSize(*trace, static_cast<int>(std::lround(cellW)), std::nullopt, t)
              .second;
    double& row = rowHeight[static_cast<std::size_t>(i / cols)];
    row = std::max(row, h);
  }
  double total = 0;
  for (const double h : rowHeight) total += h;
  if (!r.height) {
    size->height = static_cast<int>(std::lround(total));
  } else {
    // The height asked for, shared by the rows in their proportions.
    for (double& h : rowHeight) h *= size->height / total;
  }
  if (size->height < 16 || size->height > 16384)
    throw scene::InputError(
        {.origin = file.path}, "height",
        "the figure would be " + std::to_string(size->height) + " pixels tall; from 16 to 16384");

  frame::Frame figure = blankFigure(*size);
  std::vector<frame::PixelRect> rects;
  double y = 0;
  for (int row = 0; row < rows; ++row) {
    for (int c = 0; c < cols && row * cols + c < n; ++c)
      rects.push_back({c * cellW, y, cellW, rowHeight[static_cast<std::size_t>(row)]});
    y += rowHeight[static_cast<std::size_t>(row)];
  }
  // Letters and shared axes first: they decide the margins, so the legends' rows.
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const std::string name = file.letters ? letter(k) : "";
    // A shared axis is labelled on the first panel of a row (y) and the
    // bottom panel of a column (x).
    const bool yLabels = !file.shareY || i % cols == 0;
    const bool xLabels = !file.shareX || i + cols >= n;
    if (auto* p = std::get_if<frame::PhasePortrait>(&contents[k].plot)) {
      p->panelLabel = name;
      p->xLabels = xLabels;
      p->yLabels = yLabels;
    } else if (auto* d = std::get_if<frame::PhaseDiagram>(&contents[k].plot)) {
      d->title = name;
      d->xLabels = xLabels;
      d->yLabels = yLabels;
    } else if (auto* trace = std::get_if<frame::TraceFigure>(&contents[k].plot)) {
      trace->title = name;
    }
  }
  // Plots side by side share their legend's rows, so that they align.
  std::vector<int> legendRows(static_cast<std::size_t>(rows), 0);
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    int& most = legendRows[k / static_cast<std::size_t>(cols)];
    if (const auto* p = std::get_if<frame::PhasePortrait>(&contents[k].plot))
      most = std::max(most, frame::portraitLegendRows(*p, rects[k], t));
    if (const auto* d = std::get_if<frame::PhaseDiagram>(&contents[k].plot))
      most = std::max(most, frame::diagramLegendRows(*d, rects[k], t));
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const int rowLegend = legendRows[k / static_cast<std::size_t>(cols)];
    std::visit(
        [&](auto& plot) {
          using T = std::decay_t<decltype(plot)>;
          if constexpr (std::is_same_v<T, frame::PhasePortrait>) {
            plot.legendRows = rowLegend;
            frame::describePhasePortrait(plot, rects[k], t, figure);
          } else if constexpr (std::is_same_v<T, frame::PhaseDiagram>) {
            plot.legendRows = rowLegend;
            frame::describePhaseDiagram(plot, rects[k], t, figure);
          } else if constexpr (std::is_same_v<T, frame::TraceFigure>) {
            frame::describeTraceFigure(plot, rects[k], t, figure);
          } else {
            const scene::Panel& p = file.panels[k];
            const frame::PixelRect& rect = rects[k];
            placeFrame(stillFrame(p.path, *p.at, static_cast<int>(std::lround(rect.width)),
                                  static_cast<int>(std::lround(rect.height))),
                       rect, figure);
            if (file.letters) {
              figure.labels.push_back({.text = letter(k),
                                       .position = {rect.x + t.px(3), rect.y + t.px(9)},
                                       .sizePx = t.px(8),
                                       .color = frame::palette::kText,
                                       .anchor = frame::Anchor::kLeft});
            }
          }
        },
        contents[k].plot);
  }
  writeFigure(figure, path);
  return *size;
}

}  // namespace spp::pipeline
