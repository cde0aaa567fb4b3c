#include "frame/particle_view.h"

#include <algorithm>
#include <cmath>

#include "frame/body.h"
#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/shapes.h"
#include "frame/text_format.h"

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

// The external force in the lower right corner, in its own little view whose
// world unit is one pixel: gravity as the arrow (0, -g); the electric-like
// force as double-headed lines along E, since Q = h (E E - I/2) does not change
// with the sign of E.
std::optional<View> forceInset(const scene::Scene& scene, const PixelRect& rect, double u) {
  const model::Parameters& p = scene.parameters;
  if (p.g == 0.0 && p.h == 0.0) return std::nullopt;
  const double side = 110.0 * u;
  View view;
  view.camera.viewport = {rect.x + rect.width - side - 16.0 * u,
                          rect.y + rect.height - side - 40.0 * u, side, side};
  view.camera.pixelsPerUnit = 1.0;
  // Length grows with the force and saturates: g / (g + 1) of the inset.
  auto length = [&](double f) {
    return std::max(0.2, std::abs(f) / (std::abs(f) + 1.0)) * 0.8 * side;
  };
  if (p.g != 0.0) {
    const double l = length(p.g) * (p.g > 0 ? 1.0 : -1.0);
    const double x = p.h != 0.0 ? -0.3 * side : 0.0;
    view.shapes.emplace_back(
        Arrow{{x, 0.5 * l}, {x, -0.5 * l}, palette::kForce, 3.0 * u, 14.0 * u, 11.0 * u, false});
  }
  if (p.h != 0.0) {
    const double l = 0.8 * side;
    const float alpha = static_cast<float>(0.35 + 0.65 * std::abs(p.h) / (std::abs(p.h) + 1.0));
    const double x = p.g != 0.0 ? 0.15 * side : 0.0;
    for (double y : {-0.25 * side, 0.0, 0.25 * side}) {
      view.shapes.emplace_back(Arrow{{x - 0.5 * l, y},
                                     {x + 0.5 * l, y},
                                     palette::kForce.withAlpha(alpha),
                                     2.0 * u,
                                     10.0 * u,
                                     8.0 * u,
                                     true});
    }
  }
  return view;
}

}  // namespace

std::string parameterLine(const scene::Scene& scene) {
  const model::Parameters& p = scene.parameters;
  std::string line =
      "\u03b3 = " + formatNumber(p.gamma, 6) + "    \u03ba = " + formatNumber(p.kappa, 6);
  if (p.a != -1.0 || p.b != -0.5) {
    line += "    a = " + formatNumber(p.a) + "    b = " + formatNumber(p.b);
  }
  if (p.g != 0.0 || p.h == 0.0) line += "    g = " + formatNumber(p.g, 6);
  if (p.h != 0.0) line += "    h = " + formatNumber(p.h, 6);
  if (scene.equations != scene::Equations::kFull) {
    line += "    (" + std::string(scene::toString(scene.equations)) + " equations)";
  }
  return line;
}

double uiScale(const scene::RenderSettings& render) {
  return std::min(render.width / 1280.0, render.height / 720.0);
}

Camera particleCamera(const scene::RenderSettings& render, const Vec2& particle,
                      const std::optional<PathBounds>& fitBounds, const PixelRect& viewport) {
  Camera camera;
  camera.viewport = viewport;
  if (render.camera == scene::CameraMode::kFit && fitBounds && !fitBounds->empty()) {
    // The whole path, the body's reach around it, and a margin.
    const double reach = 2.5 * render.bodyRadius;
    const Vec2 lo = fitBounds->min - Vec2(reach, reach), hi = fitBounds->max + Vec2(reach, reach);
    const Vec2 size = (hi - lo) * 1.08;
    camera.center = 0.5 * (lo + hi);
    camera.pixelsPerUnit = std::min(viewport.width / size.x(), viewport.height / size.y());
  } else {
    camera.center = particle;
    camera.pixelsPerUnit = viewport.height / render.view;
  }
  return camera;
}

View particleView(const ParticleViewInput& in, const PixelRect& viewport) {
  const scene::RenderSettings& r = in.scene.render;
  const double u = uiScale(r);
  const Vec2 position(in.now.x, in.now.y);
  View view;
  view.camera = particleCamera(r, position, in.fitBounds, viewport);
  if (r.grid) view.shapes = worldGrid(view.camera, 1.0 * u);
  if (auto trail = trailLine(in.trail, in.now.t, 2.5 * u))
    view.shapes.emplace_back(std::move(*trail));

  const BodyShape body =
      bodyShape(in.now.polar.s, in.now.polar.theta, r.bodyRadius, r.deformationScale);
  view.shapes.emplace_back(Ellipse{position, body.semiMajor, body.semiMinor, body.angle,
                                   palette::kBodyFill, palette::kBodyEdge, 1.5 * u});
  // The long axis n, a little beyond the body on both sides.
  const Vec2 n(std::cos(body.angle), std::sin(body.angle));
  const double reach = 1.3 * body.semiMajor;
  view.shapes.emplace_back(
      solidLine({position - reach * n, position + reach * n}, palette::kAxis, 1.5 * u));
  // The velocity, proportional to |v|; left out when shorter than its own head.
  const Vec2 velocity(in.now.v1, in.now.v2);
  const Vec2 tip = position + r.velocityScale * velocity;
  if ((tip - position).norm() * view.camera.pixelsPerUnit > 14.0 * u) {
    view.shapes.emplace_back(
        Arrow{position, tip, palette::kVelocity, 3.0 * u, 14.0 * u, 11.0 * u, false});
  }
  return view;
}

void appendParticleView(const ParticleViewInput& in, const PixelRect& rect, Frame& frame) {
  const double u = uiScale(in.scene.render);
  frame.views.push_back(particleView(in, rect));
  if (auto inset = forceInset(in.scene, rect, u)) frame.views.push_back(std::move(*inset));
  if (!in.scene.render.labels) return;

  const double margin = 16.0 * u, left = rect.x + margin, right = rect.x + rect.width - margin;
  const double top = rect.y + 30.0 * u, bottom = rect.y + rect.height - margin;
  const std::string title = in.scene.title.empty() ? in.scene.path : in.scene.title;
  // A half-width view (layout "both") takes a smaller title.
  const bool narrow = rect.width < 900 * u;
  frame.labels.push_back(
      {title, {left, top}, (narrow ? 14.0 : 20.0) * u, palette::kText, Anchor::kLeft});
  frame.labels.push_back({"t = " + formatFixed(in.now.t, 2),
                          {right, top + (narrow ? 26.0 * u : 0.0)},
                          18.0 * u,
                          palette::kText,
                          Anchor::kRight});
  frame.labels.push_back(
      {parameterLine(in.scene), {left, bottom}, 16.0 * u, palette::kText, Anchor::kLeft});
  // The inset's legend under it: which force, and its symbol.
  const model::Parameters& p = in.scene.parameters;
  if (p.g != 0.0 || p.h != 0.0) {
    const std::string force = p.g != 0.0 && p.h != 0.0 ? "forces: g (arrow), E (lines)"
                              : p.g != 0.0             ? "gravity-like force g"
                                                       : "electric-like field E";
    frame.labels.push_back(
        {force, {right, bottom}, 14.0 * u, palette::kSubtleText, Anchor::kRight});
  }
}

Frame describeParticleFrame(const ParticleViewInput& in) {
  const scene::RenderSettings& r = in.scene.render;
  Frame frame;
  frame.width = r.width;
  frame.height = r.height;
  frame.background = palette::kBackground;
  appendParticleView(in, {0, 0, static_cast<double>(r.width), static_cast<double>(r.height)},
                     frame);
  return frame;
}

}  // namespace spp::frame
