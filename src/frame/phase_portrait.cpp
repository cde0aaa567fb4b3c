#include "frame/phase_portrait.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "frame/figure_axes.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "model/angles.h"
#include "model/reduced_model.h"

namespace spp::frame {
namespace {

using model::kPi;
using model::kTwoPi;

const char* const kPhiTicks[] = {"0", "\u03c0/2", "\u03c0", "3\u03c0/2", "2\u03c0"};

// Not among the curves' colours.
constexpr Color kNullclineF = Color::rgb(0x8c8c8c);
constexpr Color kNullclineG = Color::rgb(0xcc79a7);

// Arrows of the normalised flow on a grid: where the motion goes, not how fast.
void directionField(const PhasePortrait& p, double cell, View& view, double u) {
  const int nx = static_cast<int>(std::round(kTwoPi / cell)),
            ny = static_cast<int>(std::round(kPi / cell));
  const Color gray = Color::rgb(0xb0b0b0);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < ny; ++k) {
      const Vec2 at((i + 0.5) * kTwoPi / nx, (k + 0.5) * kPi / ny);
      const Eigen::Vector2d f = p.flow(at.x(), at.y());
      if (!f.allFinite() || f.norm() < 1e-12) continue;
      const Vec2 d = 0.35 * cell * f.normalized();
      view.shapes.emplace_back(Arrow{at - d, at + d, gray, 1.2 * u, 6.0 * u, 5.0 * u, false});
    }
  }
}

// The zero sets of F and G by marching squares. Cells where the flow is large
// are skipped: a sign change there is a pole (s = 0, tan 2psi), not a zero.
void nullclines(const PhasePortrait& p, View& view, double u) {
  const int nx = 256, ny = 128;
  std::vector<Eigen::Vector2d> grid(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  auto at = [&](int i, int k) -> Eigen::Vector2d& {
    return grid[static_cast<std::size_t>(k * (nx + 1) + i)];
  };
  for (int i = 0; i <= nx; ++i) {
    for (int k = 0; k <= ny; ++k) at(i, k) = p.flow(i * kTwoPi / nx, k * kPi / ny);
  }
  const std::array<Color, 2> colors = {kNullclineF, kNullclineG};
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < ny; ++k) {
        const double v[4] = {at(i, k)[c], at(i + 1, k)[c], at(i + 1, k + 1)[c], at(i, k + 1)[c]};
        bool finite = true;
        double largest = 0;
        for (double x : v) {
          finite = finite && std::isfinite(x);
          largest = std::max(largest, std::abs(x));
        }
        if (!finite || largest > 5.0) continue;
        const Vec2 corner[4] = {{i * kTwoPi / nx, k * kPi / ny},
                                {(i + 1) * kTwoPi / nx, k * kPi / ny},
                                {(i + 1) * kTwoPi / nx, (k + 1) * kPi / ny},
                                {i * kTwoPi / nx, (k + 1) * kPi / ny}};
        std::vector<Vec2> crossings;
        for (int e = 0; e < 4; ++e) {
          const double a = v[e], b = v[(e + 1) % 4];
          if ((a < 0) != (b < 0)) {
            const double t = a / (a - b);
            crossings.push_back(corner[e] + t * (corner[(e + 1) % 4] - corner[e]));
          }
        }
        for (std::size_t s = 0; s + 1 < crossings.size(); s += 2) {
          view.shapes.emplace_back(solidLine({crossings[s], crossings[s + 1]},
                                             colors[static_cast<std::size_t>(c)], 1.5 * u));
        }
      }
    }
  }
}

Marker::Kind markerOf(analysis::Stability s) {
  switch (s) {
    case analysis::Stability::kStable:
      return Marker::Kind::kFilledSquare;
    case analysis::Stability::kSaddle:
      return Marker::Kind::kCross;
    case analysis::Stability::kUnstable:
    case analysis::Stability::kNeutral:
      return Marker::Kind::kOpenCircle;
  }
  return Marker::Kind::kOpenCircle;
}

}  // namespace

Color curveColor(std::size_t i) {
  static constexpr std::array<Color, 5> colors = {Color::rgb(0x0072b2), Color::rgb(0xd55e00),
                                                  Color::rgb(0x009e73), Color::rgb(0xe69f00),
                                                  Color::rgb(0x56b4e9)};
  return colors[i % colors.size()];
}

PhasePortrait reducedEquationsPortrait(const model::Parameters& parameters,
                                       const PortraitElements& show) {
  const model::ReducedModel reduced(parameters);
  PhasePortrait p;
  if (show.fixedPoints) p.fixedPoints = analysis::findPhaseFixedPoints(reduced);
  p.flow = [reduced](double phi, double psi) { return reduced.flow(phi, psi); };
  p.directionField = show.directionField;
  p.nullclines = show.nullclines;
  return p;
}

std::vector<std::vector<Vec2>> foldOntoTorus(const std::vector<Vec2>& points) {
  std::vector<std::vector<Vec2>> pieces;
  std::vector<Vec2> piece;
  Vec2 previous;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p(model::wrap(points[i].x(), kTwoPi), model::wrap(points[i].y(), kPi));
    // A jump of more than half a period between samples is a wrap.
    if (i > 0 &&
        (std::abs(p.x() - previous.x()) > kPi || std::abs(p.y() - previous.y()) > 0.5 * kPi)) {
      if (piece.size() > 1) pieces.push_back(std::move(piece));
      piece.clear();
    }
    piece.push_back(p);
    previous = p;
  }
  if (piece.size() > 1) pieces.push_back(std::move(piece));
  return pieces;
}

// The portrait's place in its panel: room for the title above, tick labels
// and axis labels left and below, the parameters and the legend under the plot.
AxesLayout portraitLayout() {
  AxesLayout l;
  l.left = 78;
  l.right = 36;
  l.top = 56;
  l.bottom = 100;
  l.tickLabelSize = 17;
  l.yLabelShift = 50;
  l.titleRise = 16;
  return l;
}

AxisSpec angleAxis(double to, int quarters, const char* label) {
  AxisSpec axis{0.0, to, {}, label};
  for (int k = 0; k <= quarters; ++k) axis.ticks.push_back({k * kPi / 2, kPhiTicks[k]});
  return axis;
}

void describePhasePortrait(const PhasePortrait& p, const PixelRect& rect, double u, Frame& out) {
  // The legend stands under the plot, a line a curve (and the nullclines).
  std::vector<LegendEntry> legend;
  for (const PhaseCurve& c : p.curves) {
    if (!c.label.empty()) legend.push_back({{}, {}, "\u2014 " + c.label, c.color});
  }
  if (p.flow && p.nullclines) {
    legend.push_back({{}, {}, "\u2014 nullcline F = 0 (d\u03c6/dt = 0)", kNullclineF});
    legend.push_back({{}, {}, "\u2014 nullcline G = 0 (d\u03c8/dt = 0)", kNullclineG});
  }
  const AxesLayout layout = portraitLayout();
  const int extraLines = std::max(0, static_cast<int>(legend.size()) - 1);
  // phi over [0, 2 pi), psi over [0, pi): one scale on both axes.
  View view;
  const PixelRect plot =
      equalScalePlot(rect, layout, u, 20 * u * extraLines, kTwoPi, kPi, view.camera.pixelsPerUnit);
  view.camera.center = {kPi, 0.5 * kPi};
  view.camera.viewport = plot;

  if (p.flow && p.directionField) directionField(p, kPi / 10, view, u);
  if (p.flow && p.nullclines) nullclines(p, view, u);
  for (const PhaseCurve& c : p.curves) {
    const std::vector<std::vector<Vec2>> pieces = foldOntoTorus(c.points);
    double extent = 0;
    for (const auto& piece : pieces) {
      for (const Vec2& q : piece) extent = std::max(extent, (q - piece.front()).norm());
    }
    // An attractor that is a point (a straight motion) is drawn as a dot.
    if (extent < 1e-6 && !c.points.empty()) {
      const Vec2 at(model::wrap(c.points.back().x(), kTwoPi),
                    model::wrap(c.points.back().y(), kPi));
      view.shapes.emplace_back(Marker{at, Marker::Kind::kFilledCircle, 9 * u, c.color, 0});
      continue;
    }
    for (const std::vector<Vec2>& piece : pieces)
      view.shapes.emplace_back(solidLine(piece, c.color, c.widthPx * u));
  }
  // A point on an edge of the periodic plot stands on the opposite edge too.
  for (const analysis::PhaseFixedPoint& f : p.fixedPoints) {
    for (const double phi : {f.phi, f.phi + kTwoPi}) {
      for (const double psi : {f.psi, f.psi + kPi}) {
        if ((phi > kTwoPi && f.phi > 1e-9) || (psi > kPi && f.psi > 1e-9)) continue;
        view.shapes.emplace_back(
            Marker{{phi, psi}, markerOf(f.stability), 13 * u, palette::kText, 2.2 * u});
      }
    }
  }
  if (p.current) {
    const Vec2 now(model::wrap(p.current->x(), kTwoPi), model::wrap(p.current->y(), kPi));
    view.shapes.emplace_back(
        Marker{now, Marker::Kind::kFilledCircle, 12 * u, palette::kVelocity, 0});
  }
  // The frame, over the curves.
  view.shapes.emplace_back(plotFrame({0, 0}, {kTwoPi, kPi}, layout, u));
  out.views.push_back(std::move(view));

  View marks = pixelView(rect);
  describeAxes(plot, angleAxis(kTwoPi, 4, "\u03c6"), angleAxis(kPi, 2, "\u03c8"), layout, u, marks,
               out);
  out.views.push_back(std::move(marks));
  const double belowTicks = plot.y + plot.height + layout.tickLength * u;
  if (!p.subtitle.empty()) {
    out.labels.push_back(
        {p.subtitle, {plot.x, belowTicks + 82 * u}, 15 * u, palette::kSubtleText, Anchor::kLeft});
  }
  describeTitle(p.panelLabel.empty() ? p.title : p.panelLabel + " " + p.title, plot, layout, u,
                out);
  describeLegendColumn(legend, {plot.x + plot.width, belowTicks + 50 * u}, 20, 15, u, out);
}

}  // namespace spp::frame
