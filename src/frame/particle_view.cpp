#include "frame/particle_view.h"

#include <algorithm>
#include <cmath>

#include "frame/body.h"
#include "frame/figure_axes.h"
#include "frame/force_glyph.h"
#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"
#include "model/forces.h"

namespace spp::frame {
namespace {

// The trail fades linearly with age, from nearly opaque to nothing at the span.
std::optional<Polyline> trailLine(const Trail& trail, double now, double widthPx) {
  if (trail.size() < 2 || trail.span() <= 0.0) return std::nullopt;
  Polyline p;
  p.widthPx = widthPx;
  p.points.reserve(trail.size());
  p.colors.reserve(trail.size());
  for (std::size_t i = 0; i < trail.size(); ++i) {
    const double age = std::clamp((now - trail[i].t) / trail.span(), 0.0, 1.0);
    p.points.push_back(trail[i].position);
    p.colors.push_back(palette::kTrail.withAlpha(static_cast<float>(0.9 * (1.0 - age))));
  }
  return p;
}

// The inset's side per force, and the strip each band of labels takes.
constexpr double kInsetSide = 110.0;
constexpr double kTopBand = 44.0;
constexpr double kBottomBand = 36.0;
// Labels stand on panels the trail and the grid show through only faintly.
constexpr Color kPanel = Color::rgb(0xffffff, 0.85f);

Box pixelBox(const PixelRect& r, const Color& fill) {
  return {toWorld({r.x, r.y + r.height}), toWorld({r.x + r.width, r.y}), fill};
}

// The external forces in the lower right corner, in their own little view
// whose world unit is one pixel, one square cell per force so that no
// indicator reaches into another or out of the inset: a force on v as an
// arrow along it; a tensor on S as double-headed lines along its axis, since
// Q = h (E E - I/2) does not change with the sign of E.
std::optional<View> forceInset(const model::Parameters& p, const PixelRect& rect, double u) {
  const std::vector<const model::ForceField*> forces = model::activeForces(p);
  if (forces.empty()) return std::nullopt;
  const double side = kInsetSide * u;
  const double width = side * static_cast<double>(forces.size());
  const PixelRect inset{rect.x + rect.width - width - 16.0 * u,
                        rect.y + rect.height - side - (kBottomBand + 4.0) * u, width, side};
  View view = pixelView(inset);
  view.shapes.emplace_back(pixelBox(inset, kPanel));
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const model::ForceField& f = *forces[i];
    const double strength = f.strengthIn(p);
    const Vec2 centre =
        toWorld({inset.x + (static_cast<double>(i) + 0.5) * side, inset.y + 0.5 * side});
    if (f.actsOnVelocity()) {
      // Length grows with the force and saturates: F / (F + 1) of the cell.
      const double magnitude = std::abs(strength) * Vec2(f.force[0], f.force[1]).norm();
      const double l = std::max(0.2, magnitude / (magnitude + 1.0)) * 0.8 * side;
      const Vec2 along = forceDirection(f, strength);
      view.shapes.emplace_back(Arrow{.from = centre + (-0.5 * l) * along,
                                     .to = centre + (0.5 * l) * along,
                                     .color = palette::kForce,
                                     .widthPx = 3.0 * u,
                                     .headLengthPx = 14.0 * u,
                                     .headWidthPx = 11.0 * u});
    }
    if (f.actsOnDeformation()) {
      // Fainter for a weaker field.
      const float alpha =
          static_cast<float>(0.35 + 0.65 * std::abs(strength) / (std::abs(strength) + 1.0));
      appendFieldLines(f, centre, side, palette::kForce.withAlpha(alpha), u, view);
    }
  }
  return view;
}

// Under the inset: which force, and its symbol.
std::string forceLegend(const model::Parameters& p) {
  const std::vector<const model::ForceField*> forces = model::activeForces(p);
  if (forces.size() == 1) return std::string(forces.front()->name);
  std::string out = "forces: ";
  for (std::size_t i = 0; i < forces.size(); ++i) {
    out += (i ? ", " : "") + std::string(forces[i]->fieldSymbol) +
           (forces[i]->actsOnVelocity() ? " (arrow)" : " (lines)");
  }
  return out;
}

// The part of the view that the title and parameter bands and the force
// inset leave uncovered: where a fit camera places the path.
PixelRect uncovered(const ParticleViewInput& in, const PixelRect& rect, double u) {
  PixelRect clear = rect;
  if (in.style.labels) {
    clear.y += kTopBand * u;
    clear.height -= (kTopBand + kBottomBand) * u;
  }
  const std::size_t forces = model::activeForces(in.caption.parameters).size();
  if (forces > 0) clear.width -= (kInsetSide * static_cast<double>(forces) + 24.0) * u;
  if (clear.width < 0.5 * rect.width || clear.height < 0.5 * rect.height) return rect;
  return clear;
}

// The least length of the body on screen, in pixels at 720p.
constexpr double kMinBodyPx = 40.0;

// How far the body's edge is from its centre along the unit vector d.
double edgeDistance(const BodyShape& body, const Vec2& d) {
  const double c = std::cos(body.angle), s = std::sin(body.angle);
  const double along = d.x() * c + d.y() * s, across = -d.x() * s + d.y() * c;
  return 1.0 / std::hypot(along / body.semiMajor, across / body.semiMinor);
}

}  // namespace

double uiScale(int width, int height) {
  // Not below 0.7: on a small image, text of 14 px and a shortened title
  // rather than text no one can read.
  return std::max(0.7, std::min(width / 1280.0, height / 720.0));
}

Camera particleCamera(const ParticleStyle& style, const Vec2& particle,
                      const std::optional<PathBounds>& fitBounds, const PixelRect& viewport) {
  Camera camera;
  camera.viewport = viewport;
  if (style.camera == CameraMode::kFit && fitBounds && !fitBounds->empty()) {
    // The whole path, the body's reach around it, and a margin.
    const double reach = 2.5 * style.bodyRadius;
    const Vec2 lo = fitBounds->min - Vec2(reach, reach), hi = fitBounds->max + Vec2(reach, reach);
    const Vec2 size = (hi - lo) * 1.08;
    camera.center = 0.5 * (lo + hi);
    camera.pixelsPerUnit = std::min(viewport.width / size.x(), viewport.height / size.y());
  } else {
    camera.center = particle;
    camera.pixelsPerUnit = viewport.height / style.view;
  }
  return camera;
}

View particleView(const ParticleViewInput& in, const PixelRect& viewport) {
  const ParticleStyle& r = in.style;
  const double u = uiScale(in.frameWidth, in.frameHeight);
  const Vec2 position(in.now.x, in.now.y);
  View view;
  if (r.camera == CameraMode::kFit) {
    // The whole path where no band or inset covers it; the view still
    // draws over the whole rectangle.
    view.camera =
        particleCamera(r, position, in.fitBounds, uncovered(in, viewport, u)).over(viewport);
  } else {
    view.camera = particleCamera(r, position, in.fitBounds, viewport);
  }
  if (r.grid) view.shapes = worldGrid(view.camera, 1.0 * u);
  if (auto trail = trailLine(in.trail, in.now.t, 2.5 * u))
    view.shapes.emplace_back(std::move(*trail));

  // The body keeps its world size while it reads (the follow camera's 46 px
  // at 720p); a fit camera over a long path would shrink it to a few
  // pixels, so there it is drawn at least kMinBodyPx across, a glyph of the
  // particle, and its velocity arrow with it.
  const double radius = std::max(r.bodyRadius, 0.5 * kMinBodyPx * u / view.camera.pixelsPerUnit);
  const double enlarged = radius / r.bodyRadius;
  const BodyShape body = bodyShape(in.now.polar.s, in.now.polar.theta, radius, r.deformationScale);
  // The body and its long axis n, a little beyond it on both sides.
  appendBody(position, body, 1.5 * u, view);
  // The velocity, proportional to |v|, from the body's edge so that the body
  // hides none of it; left out when shorter than its own head.
  const Vec2 velocity(in.now.v1, in.now.v2);
  const double speed = velocity.norm();
  const Vec2 start =
      speed > 0.0 ? position + edgeDistance(body, velocity / speed) * velocity / speed : position;
  const Vec2 tip = start + enlarged * r.velocityScale * velocity;
  if ((tip - start).norm() * view.camera.pixelsPerUnit > 14.0 * u) {
    view.shapes.emplace_back(Arrow{.from = start,
                                   .to = tip,
                                   .color = palette::kVelocity,
                                   .widthPx = 3.0 * u,
                                   .headLengthPx = 14.0 * u,
                                   .headWidthPx = 11.0 * u});
  }
  return view;
}

void appendParticleView(const ParticleViewInput& in, const PixelRect& rect, Frame& frame) {
  const double u = uiScale(in.frameWidth, in.frameHeight);
  frame.views.push_back(particleView(in, rect));
  const model::Parameters& p = in.caption.parameters;
  if (auto inset = forceInset(p, rect, u)) frame.views.push_back(std::move(*inset));
  if (!in.style.labels) return;

  const double margin = 16.0 * u, left = rect.x + margin, right = rect.x + rect.width - margin;
  const double top = rect.y + 30.0 * u, bottom = rect.y + rect.height - 12.0 * u;
  // A half-width view (layout "both") takes a smaller title, the time under it.
  const bool narrow = rect.width < 900 * u;
  const double titleSize = (narrow ? 15.0 : 20.0) * u, timeSize = (narrow ? 15.0 : 18.0) * u;
  const double topBand = (narrow ? kTopBand + 22.0 : kTopBand) * u;
  View panels = pixelView(rect);
  panels.shapes.emplace_back(pixelBox({rect.x, rect.y, rect.width, topBand}, kPanel));
  panels.shapes.emplace_back(pixelBox(
      {rect.x, rect.y + rect.height - kBottomBand * u, rect.width, kBottomBand * u}, kPanel));
  frame.views.push_back(std::move(panels));

  const Label time = timeLabel(in.now.t, {right, top + (narrow ? 24.0 * u : 0.0)}, timeSize);
  Label title{.text = in.caption.title,
              .position = {left, top},
              .sizePx = titleSize,
              .color = palette::kText,
              .anchor = Anchor::kLeft};
  title.maxWidthPx =
      right - left - (narrow ? 0.0 : estimatedTextWidth(time.text, timeSize) + margin);
  frame.labels.push_back(std::move(title));
  frame.labels.push_back(time);
  const bool forces = !model::activeForces(p).empty();
  const std::string legend = forces ? forceLegend(p) : std::string();
  const double legendSize = 14.0 * u;
  Label parameters{.text = parameterLine(in.caption),
                   .position = {left, bottom},
                   .sizePx = 16.0 * u,
                   .color = palette::kText,
                   .anchor = Anchor::kLeft};
  parameters.maxWidthPx =
      right - left - (forces ? estimatedTextWidth(legend, legendSize) + margin : 0.0);
  frame.labels.push_back(std::move(parameters));
  if (forces) {
    frame.labels.push_back({.text = legend,
                            .position = {right, bottom},
                            .sizePx = legendSize,
                            .color = palette::kSubtleText,
                            .anchor = Anchor::kRight});
  }
}

Frame describeParticleFrame(const ParticleViewInput& in) {
  Frame frame;
  frame.width = in.frameWidth;
  frame.height = in.frameHeight;
  frame.background = palette::kBackground;
  appendParticleView(
      in, {0, 0, static_cast<double>(in.frameWidth), static_cast<double>(in.frameHeight)}, frame);
  return frame;
}

}  // namespace spp::frame
