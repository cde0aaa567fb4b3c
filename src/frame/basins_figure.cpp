#include "frame/basins_figure.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "frame/figure_axes.h"
#include "frame/palette.h"
#include "frame/phase_portrait.h"
#include "frame/shapes.h"
#include "frame/text_format.h"
#include "model/angles.h"

namespace spp::frame {
namespace {

using model::kPi;
using model::kTwoPi;

const char* const kAngleTicks[] = {"0", "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0"};
// Not among curveColor's.
constexpr Color kFailedColor = Color::rgb(0x8c8c8c);

AxisSpec angleAxis(double to, int quarters, const char* label) {
  AxisSpec axis{0.0, to, {}, label};
  for (int k = 0; k <= quarters; ++k) axis.ticks.push_back({k * kPi / 2, kAngleTicks[k]});
  return axis;
}
AxisSpec phiAxis() { return angleAxis(kTwoPi, 4, "initial \u03c6"); }
AxisSpec psiAxis() { return angleAxis(kPi, 2, "initial \u03c8"); }

// Markers shrink as the states crowd the plot: 4 pt at 64 states, never
// under 1 pt.
double markerPt(std::int64_t samples) {
  return std::clamp(4.0 * std::sqrt(64.0 / static_cast<double>(std::max<std::int64_t>(samples, 1))),
                    1.0, 4.0);
}

// Five colours (Okabe-Ito), then the next shape: no two groups look alike.
Marker groupMarker(std::size_t i, double sizePx) {
  static constexpr std::array<Marker::Kind, 5> kinds = {
      Marker::Kind::kFilledCircle, Marker::Kind::kFilledSquare, Marker::Kind::kDiamond,
      Marker::Kind::kTriangleUp, Marker::Kind::kTriangleDown};
  return {.center = Vec2::Zero(),
          .kind = kinds[i / 5 % kinds.size()],
          .sizePx = sizePx,
          .color = curveColor(i),
          .strokePx = 0};
}
Marker failedMarker(double sizePx) {
  return {.center = Vec2::Zero(),
          .kind = Marker::Kind::kCross,
          .sizePx = sizePx,
          .color = kFailedColor,
          .strokePx = std::max(0.5, 0.2 * sizePx)};
}

std::string shareText(const std::string& name, std::size_t count, std::int64_t samples) {
  const double percent = 100.0 * static_cast<double>(count) / static_cast<double>(samples);
  return name + ": " + formatNumber(percent, 3) + " % (" + std::to_string(count) + " of " +
         std::to_string(samples) + ")";
}

std::vector<LegendEntry> legendOf(const BasinsFigure& f, const Typesetting& t) {
  const std::vector<std::string> texts = basinLegendTexts(f);
  std::vector<LegendEntry> legend;
  // The legend's markers at one size, whatever the plot's.
  const double size = t.px(4.0);
  for (std::size_t i = 0; i < f.groups.size(); ++i)
    legend.push_back(markerEntry(groupMarker(i, size), texts[i]));
  if (!f.failed.empty()) legend.push_back(markerEntry(failedMarker(size), texts.back()));
  return legend;
}

}  // namespace

std::vector<std::string> basinLegendTexts(const BasinsFigure& f) {
  std::vector<std::string> texts;
  for (const BasinGroup& g : f.groups)
    texts.push_back(shareText(g.name, g.starts.size(), f.samples));
  if (!f.failed.empty())
    texts.push_back(shareText("failed numerically", f.failed.size(), f.samples));
  return texts;
}

void describeBasinsFigure(const BasinsFigure& f, const PixelRect& rect, const Typesetting& t,
                          Frame& out) {
  const AxesLayout layout;
  const std::vector<LegendEntry> legend = legendOf(f, t);
  const Margins margins =
      axesMargins(phiAxis(), psiAxis(), titleLines(f.title, rect, layout, t), layout, t);
  const int rows = legendRows(legend, rect.width - margins.left - t.px(layout.edge), layout, t);
  const double below = roomForRows(rows + (f.subtitle.empty() ? 0 : 1), layout, t);
  View view;
  // phi and psi at one scale: a basin's shape is not stretched.
  const PixelRect plot =
      equalScalePlot(rect, margins, below, kTwoPi, kPi, view.camera.pixelsPerUnit);
  view.camera.viewport = plot;
  view.camera.center = {kPi, 0.5 * kPi};
  view.camera.yScale = 1;
  // Markers on the plot's edges stand whole, over the frame: a view of the
  // same map over the whole panel.
  View marks{view.camera.over(rect), {}};
  marks.shapes.emplace_back(plotFrame({0, 0}, {kTwoPi, kPi}, layout, t));
  const double size = t.px(markerPt(f.samples));
  auto place = [&](Marker m, const Vec2& at) {
    m.center = {model::wrap(at.x(), kTwoPi), model::wrap(at.y(), kPi)};
    marks.shapes.emplace_back(m);
  };
  // The largest basin first, under the smaller ones, which stay visible.
  for (std::size_t i = 0; i < f.groups.size(); ++i)
    for (const Vec2& at : f.groups[i].starts) place(groupMarker(i, size), at);
  for (const Vec2& at : f.failed) place(failedMarker(size), at);
  out.views.push_back(std::move(marks));

  describeSurround(plot, rect, margins, phiAxis(), psiAxis(), f.title, f.subtitle, legend, layout,
                   t, out);
}

}  // namespace spp::frame
