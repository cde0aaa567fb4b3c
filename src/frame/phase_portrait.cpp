#include "frame/phase_portrait.h"

#include <algorithm>
#include <array>
#include <cmath>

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

void describePhasePortrait(const PhasePortrait& p, const PixelRect& rect, double u, Frame& out) {
  // Room for the title above, tick labels and axis labels left and below.
  // The legend stands under the plot, a line a curve (and the nullclines).
  int legendLines = 0;
  for (const PhaseCurve& c : p.curves) legendLines += !c.label.empty();
  if (p.flow && p.nullclines) legendLines += 2;
  const double left = 78 * u, right = 36 * u, top = 56 * u;
  const double bottom = 100 * u + 20 * u * std::max(0, legendLines - 1);
  const double availableW = rect.width - left - right, availableH = rect.height - top - bottom;
  const double scale = std::min(availableW / kTwoPi, availableH / kPi);
  const double plotW = scale * kTwoPi, plotH = scale * kPi;
  const PixelRect plot{rect.x + left + 0.5 * (availableW - plotW),
                       rect.y + top + 0.5 * (availableH - plotH), plotW, plotH};
  View view;
  view.camera.center = {kPi, 0.5 * kPi};
  view.camera.pixelsPerUnit = scale;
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
  view.shapes.emplace_back(
      solidLine({{0, 0}, {kTwoPi, 0}, {kTwoPi, kPi}, {0, kPi}, {0, 0}}, palette::kText, 1.5 * u));
  out.views.push_back(std::move(view));

  // Ticks, drawn outside the plot in a view of the whole rect (pixels as world units).
  View ticks = pixelView(rect);
  const auto pixel = toWorld;  // y down -> this view's world
  const double tick = 7 * u;
  const Camera& plotCamera = out.views.back().camera;
  for (int k = 0; k <= 4; ++k) {
    const Vec2 at = plotCamera.toPixels({k * kPi / 2, 0});
    ticks.shapes.emplace_back(
        solidLine({pixel(at), pixel(at + Vec2(0, tick))}, palette::kText, 1.5 * u));
    out.labels.push_back(
        {kPhiTicks[k], at + Vec2(0, tick + 20 * u), 17 * u, palette::kText, Anchor::kCenter});
  }
  for (int k = 0; k <= 2; ++k) {
    const Vec2 at = plotCamera.toPixels({0, k * kPi / 2});
    ticks.shapes.emplace_back(
        solidLine({pixel(at), pixel(at - Vec2(tick, 0))}, palette::kText, 1.5 * u));
    out.labels.push_back(
        {kPhiTicks[k], at + Vec2(-tick - 6 * u, 6 * u), 17 * u, palette::kText, Anchor::kRight});
  }
  out.views.push_back(std::move(ticks));

  // Axis labels, title, panel label, legend.
  out.labels.push_back({"\u03c6",
                        {plot.x + 0.5 * plot.width, plot.y + plot.height + tick + 50 * u},
                        22 * u,
                        palette::kText,
                        Anchor::kCenter});
  out.labels.push_back({"\u03c8",
                        {plot.x - tick - 50 * u, plot.y + 0.5 * plot.height + 8 * u},
                        22 * u,
                        palette::kText,
                        Anchor::kCenter});
  if (!p.subtitle.empty()) {
    out.labels.push_back({p.subtitle,
                          {plot.x, plot.y + plot.height + tick + 82 * u},
                          15 * u,
                          palette::kSubtleText,
                          Anchor::kLeft});
  }
  std::string title = p.panelLabel.empty() ? p.title : p.panelLabel + " " + p.title;
  out.labels.push_back({title, {plot.x, plot.y - 16 * u}, 18 * u, palette::kText, Anchor::kLeft});
  std::vector<std::pair<std::string, Color>> legend;
  for (const PhaseCurve& c : p.curves) {
    if (!c.label.empty()) legend.emplace_back("\u2014 " + c.label, c.color);
  }
  if (p.flow && p.nullclines) {
    legend.emplace_back("\u2014 nullcline F = 0 (d\u03c6/dt = 0)", kNullclineF);
    legend.emplace_back("\u2014 nullcline G = 0 (d\u03c8/dt = 0)", kNullclineG);
  }
  double legendY = plot.y + plot.height + tick + 50 * u;
  for (const auto& [text, color] : legend) {
    out.labels.push_back({text, {plot.x + plot.width, legendY}, 15 * u, color, Anchor::kRight});
    legendY += 20 * u;
  }
}

}  // namespace spp::frame
