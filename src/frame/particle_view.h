#pragma once

#include <optional>

#include "frame/captions.h"
#include "frame/frame.h"
#include "frame/trail.h"
#include "simulation/run.h"
#include "util/enum_names.h"

namespace spp::frame {

// The camera of the particle view: centred on the particle, or framing the
// whole rendered path (which needs its bounds before the first frame).
enum class CameraMode { kFollow, kFit };
inline constexpr util::NameTable<CameraMode, 2> kCameraNames{{
    {"follow", CameraMode::kFollow},
    {"fit", CameraMode::kFit},
}};

// How the particle view draws the particle ([render] keys).
struct ParticleStyle {
  CameraMode camera = CameraMode::kFollow;
  double view = 14.0;        // world units shown across the image's height (follow)
  double trail = 30.0;       // time span of the trail
  double bodyRadius = 0.45;  // radius of the undeformed, circular body (world units)
  // The body's aspect ratio is exp(deformation_scale * s): monotonic in s, area
  // pi R^2 whatever s, as the model's traceless S conserves the area.
  double deformationScale = 0.5;
  double velocityScale = 0.6;  // arrow length = velocity_scale * |v| (world units)
  bool grid = true;
  bool labels = true;  // title, time, parameters
};

// The world rectangle a run covers, for the `fit` camera.
struct PathBounds {
  Vec2 min{INFINITY, INFINITY};
  Vec2 max{-INFINITY, -INFINITY};
  void add(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.x() <= max.x()); }
};

Camera particleCamera(const ParticleStyle& style, const Vec2& particle,
                      const std::optional<PathBounds>& fitBounds, const PixelRect& viewport);

// Everything the particle view shows at one instant, in world coordinates:
// grid, trail, body, long axis n, velocity arrow, the external force, and the
// labels (title, time, parameters). A pure function: no GL, no I/O.
struct ParticleViewInput {
  const simulation::Sample& now;
  const Trail& trail;
  const ParticleStyle& style;
  const RunCaption& caption;
  int frameWidth = 1280;  // of the whole frame, which sets the sizes of lines and text
  int frameHeight = 720;
  std::optional<PathBounds> fitBounds;
};
Frame describeParticleFrame(const ParticleViewInput& input);
// The same into a part of a larger frame (render.layout = "both").
void appendParticleView(const ParticleViewInput& input, const PixelRect& rect, Frame& frame);

// The pieces, for tests and for other layouts.
View particleView(const ParticleViewInput& input, const PixelRect& viewport);
// Line widths and text sizes scale with the image (1280x720 = 1), by its
// smaller ratio so that labels fit a narrow image too.
double uiScale(int width, int height);

}  // namespace spp::frame
