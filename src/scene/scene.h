#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "model/parameters.h"

namespace spp::scene {

// Which equations a scene integrates (model.equations).
enum class Equations {
  kFull,      // "full": the tensor form of eqs (1.1)-(1.2)
  kReduced,   // "reduced": the two-variable phi-psi equations
  kReducedS,  // "reduced-s": the three-variable equations that keep s
};

enum class Method { kDopri5, kRk4 };

std::string_view toString(Equations e);
std::string_view toString(Method m);

struct InitialConditions {
  // Defaults: a small generic state on no symmetry axis (SPEC.md), so that no
  // symmetric solution is picked by accident.
  Eigen::Vector2d v{0.3, 0.1};
  Eigen::Vector2d S{0.05, -0.02};
  Eigen::Vector2d position{0.0, 0.0};
  // For the reduced equations; psi inside (pi/4, 3pi/4), where s > 0 for b < 0.
  double phi = 1.0;
  double psi = 1.3;
  double s = 0.3;
};

struct IntegratorSettings {
  Method method = Method::kDopri5;
  double dt = 1e-4;  // rk4's step, dopri5's first step
  double rtol = 1e-9;
  double atol = 1e-12;
};

struct TimeSettings {
  double transient = 500.0;
  double duration = 100.0;
};

enum class Antialias { kAnalytic, kMsaa4, kNone };
enum class Layout { kParticle, kPortrait, kBoth };
std::string_view toString(Layout l);
enum class CameraMode { kFollow, kFit };
std::string_view toString(Antialias a);
std::string_view toString(CameraMode c);

// [render]: how `spp render` turns the run into frames.
struct RenderSettings {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double speed = 4.0;  // simulated time units per second of video
  Antialias antialias = Antialias::kAnalytic;
  CameraMode camera = CameraMode::kFollow;
  double view = 14.0;        // world units shown across the image's height (follow)
  double trail = 30.0;       // time span of the trail
  double bodyRadius = 0.45;  // radius of the undeformed, circular body (world units)
  // The body's aspect ratio is exp(deformation_scale * s): monotonic in s, area
  // pi R^2 whatever s, as the model's traceless S conserves the area.
  double deformationScale = 0.5;
  double velocityScale = 0.6;  // arrow length = velocity_scale * |v| (world units)
  bool grid = true;
  bool labels = true;
  int pngLevel = 1;                   // zlib level 0-9: 1 is fast and, on flat colours, small
  Layout layout = Layout::kParticle;  // the particle, its phi-psi portrait, or both side by side
};

// [portrait]: the phi-psi figure of `spp portrait` and of render.layout.
struct PortraitSettings {
  // Extra initial states, each drawn as its own attractor (the scene's
  // [initial] is always the first): coexisting attractors side by side.
  std::vector<InitialConditions> initial;
  bool directionField = true;
  bool nullclines = false;
  bool fixedPoints = true;
  int width = 1600;  // the figure of `spp portrait`
  int height = 1200;
};

// A validated scene: every value present, in range, with its defaults filled.
struct Scene {
  std::string path;
  std::string title;
  Equations equations = Equations::kFull;
  model::Parameters parameters;
  InitialConditions initial;
  IntegratorSettings integrator;
  TimeSettings time;
  RenderSettings render;
  PortraitSettings portrait;
  toml::table document;  // the file after --set overrides, as read
};

}  // namespace spp::scene
