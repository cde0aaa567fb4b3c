#include "frame/bifurcation_diagram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "frame/figure_axes.h"
#include "frame/palette.h"
#include "frame/phase_portrait.h"
#include "frame/shapes.h"
#include "frame/text_format.h"

namespace spp::frame {
namespace {

constexpr double kBranchWidthPt = 1.0;
constexpr double kMarkerPt = 5.5;
// Room around the data, so that no branch runs along the plot's frame.
constexpr double kPadFraction = 0.05;

Polyline branchLine(std::vector<Vec2> points, bool stable, const Color& color,
                    const Typesetting& t) {
  Polyline p = solidLine(std::move(points), color, t.px(kBranchWidthPt));
  if (!stable) p.dashPx = {t.px(kUnstableDashPt), t.px(kUnstableGapPt)};
  return p;
}

// [lo, hi] padded; a single value gets a span of its own size (or 1 at 0).
std::pair<double, double> padded(double lo, double hi) {
  double span = hi - lo;
  if (!(span > 0)) {
    span = std::abs(lo) > 0 ? std::abs(lo) : 1.0;
    return {lo - 0.5 * span, hi + 0.5 * span};
  }
  return {lo - kPadFraction * span, hi + kPadFraction * span};
}

// A special point between two samples (in the parameter, the nearest to
// their midpoint), else the second sample.
Vec2 junctionBetween(const BranchSample& a, const BranchSample& b,
                     const std::vector<BifurcationPoint>& special) {
  const double lo = std::min(a.param, b.param), hi = std::max(a.param, b.param);
  Vec2 best(b.param, b.measure);
  double nearest = std::numeric_limits<double>::infinity();
  for (const BifurcationPoint& p : special) {
    const double off = std::abs(p.param - 0.5 * (lo + hi));
    if (p.param >= lo && p.param <= hi && off < nearest) best = {p.param, p.measure}, nearest = off;
  }
  return best;
}

}  // namespace

std::string specialPointName(const std::string& type) {
  if (type == "hopf") return "Hopf";
  std::string name = type;
  std::replace(name.begin(), name.end(), '-', ' ');
  return name;
}

Marker::Kind specialPointMarker(const std::string& type) {
  if (type == "hopf") return Marker::Kind::kFilledSquare;
  if (type == "fold") return Marker::Kind::kTriangleUp;
  if (type == "branch-point") return Marker::Kind::kDiamond;
  if (type == "fold-of-cycles") return Marker::Kind::kTriangleDown;
  if (type == "period-doubling") return Marker::Kind::kOpenSquare;
  if (type == "torus") return Marker::Kind::kOpenCircle;
  if (type == "homoclinic") return Marker::Kind::kCross;
  return Marker::Kind::kFilledCircle;
}

void describeBifurcationDiagram(const BifurcationDiagram& d, const PixelRect& rect,
                                const Typesetting& t, Frame& out) {
  const AxesLayout layout;
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  bool anyStable = false, anyUnstable = false;
  auto extend = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const DiagramBranch& b : d.branches) {
    for (const BranchSample& s : b.samples) {
      extend(s.param, s.measure);
      (s.stable ? anyStable : anyUnstable) = true;
    }
  }
  for (const BifurcationPoint& p : d.special) extend(p.param, p.measure);
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // nothing to draw: empty axes
  std::tie(x0, x1) = padded(x0, x1);
  std::tie(y0, y1) = padded(y0, y1);

  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < d.branches.size(); ++i) {
    if (d.branches[i].label.empty()) continue;
    legend.push_back(lineEntry(branchLine({}, true, curveColor(i), t), d.branches[i].label));
  }
  // One branch: the samples in its colour; several: in the text's, for all of them.
  const Color sample = d.branches.size() == 1 ? curveColor(0) : palette::kText;
  if (anyStable) legend.push_back(lineEntry(branchLine({}, true, sample, t), "stable"));
  if (anyUnstable) legend.push_back(lineEntry(branchLine({}, false, sample, t), "unstable"));
  auto markerOf = [&](const BifurcationPoint& p, const Vec2& at) {
    return Marker{at, specialPointMarker(p.type), t.px(kMarkerPt), palette::kText, t.px(0.75)};
  };
  for (const BifurcationPoint& p : d.special) {
    legend.push_back(markerEntry(
        markerOf(p, Vec2::Zero()),
        specialPointName(p.type) + ", " + d.paramSymbol + " = " + formatNumber(p.param)));
  }

  const AxisSpec x{x0, x1, niceTicks(x0, x1, 6), d.xLabel, true};
  const AxisSpec y{y0, y1, niceTicks(y0, y1, 6), d.yLabel, true};
  const Margins margins = axesMargins(x, y, titleLines(d.title, rect, layout, t), layout, t);
  const double left = rect.x + margins.left, right = rect.x + rect.width - t.px(layout.edge);
  const int rows = legendRows(legend, right - left, layout, t);
  const PixelRect plot = plotArea(rect, margins, roomForRows(rows, layout, t));
  View view = plotView(plot);
  auto toPlot = [&](double px, double py) {
    return Vec2((px - x0) / (x1 - x0) * plot.width, (py - y0) / (y1 - y0) * plot.height);
  };
  for (std::size_t i = 0; i < d.branches.size(); ++i) {
    const std::vector<BranchSample>& s = d.branches[i].samples;
    const Color color = curveColor(i);
    std::vector<Vec2> run;
    std::optional<Vec2> next;  // where the next run starts, before its first sample
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (next) run.push_back(*next), next.reset();
      run.push_back(toPlot(s[j].param, s[j].measure));
      const bool ends = j + 1 == s.size() || s[j + 1].stable != s[j].stable;
      if (!ends) continue;
      // The next run starts where this one ends: the branch unbroken at the
      // change, which is at the special point between the two samples where
      // one was located there (a Hopf point), else at the next sample.
      if (j + 1 < s.size()) {
        const Vec2 junction = junctionBetween(s[j], s[j + 1], d.special);
        run.push_back(toPlot(junction.x(), junction.y()));
        if (junction != Vec2(s[j + 1].param, s[j + 1].measure)) {
          next = toPlot(junction.x(), junction.y());
        }
      }
      if (run.size() > 1)
        view.shapes.emplace_back(branchLine(std::move(run), s[j].stable, color, t));
      run.clear();
    }
  }
  // Markers whole at the plot's edges: in a view of the same map over the figure.
  View marks{view.camera.over(rect), {}};
  marks.shapes.emplace_back(plotFrame({0, 0}, {plot.width, plot.height}, layout, t));
  for (const BifurcationPoint& p : d.special) {
    marks.shapes.emplace_back(markerOf(p, toPlot(p.param, p.measure)));
  }
  out.views.push_back(std::move(view));
  out.views.push_back(std::move(marks));

  describeSurround(plot, rect, margins, x, y, d.title, "", legend, layout, t, out);
}

}  // namespace spp::frame
