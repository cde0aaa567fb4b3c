#include "scene/scene_loader.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/polar_view.h"
#include "scene/input_error.h"
#include "scene/table_reader.h"

namespace spp::scene {
namespace {

std::string inQuotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string show(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// A number that must be > 0 (or >= 0 with allowZero), with its default.
double boundedBelow(TableReader& r, std::string_view key, double fallback, bool allowZero,
                    const std::string& why = "") {
  const std::optional<double> value = r.number(key);
  if (!value) return fallback;
  if (allowZero ? *value < 0.0 : *value <= 0.0) {
    r.fail(key,
           std::string("must be ") + (allowZero ? ">= 0" : "> 0") + ", got " + show(*value) + why);
  }
  return *value;
}

int integerIn(TableReader& r, std::string_view key, int fallback, std::int64_t lo,
              std::int64_t hi) {
  const std::optional<std::int64_t> value = r.integer(key);
  if (!value) return fallback;
  if (*value < lo || *value > hi) {
    r.fail(key, "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                    std::to_string(*value));
  }
  return static_cast<int>(*value);
}

// The largest renderbuffer Mesa's llvmpipe offers here (GL_MAX_RENDERBUFFER_SIZE).
constexpr int kMaxImageSide = 16384;

void readModel(TableReader r, Scene& scene) {
  if (const auto eq = r.string("equations")) {
    if (*eq == "full")
      scene.equations = Equations::kFull;
    else if (*eq == "reduced")
      scene.equations = Equations::kReduced;
    else if (*eq == "reduced-s")
      scene.equations = Equations::kReducedS;
    else
      r.fail("equations", "expected \"full\", \"reduced\" or \"reduced-s\", got " + inQuotes(*eq));
  }
  model::Parameters& p = scene.parameters;
  p.gamma = r.requiredNumber("gamma");
  p.kappa = r.requiredNumber("kappa");
  if (p.kappa <= 0.0)
    r.fail("kappa", "must be > 0 (the deformation relaxes), got " + show(p.kappa));
  p.a = r.number("a").value_or(p.a);
  p.b = r.number("b").value_or(p.b);
  p.g = r.number("g").value_or(p.g);
  p.h = r.number("h").value_or(p.h);
  r.finish();
}

void readInitialInto(TableReader r, const Scene& scene, InitialConditions& init) {
  if (const auto position = r.pair("position")) init.position = *position;
  const bool tensorGiven = r.has("v") || r.has("S");
  if (scene.equations == Equations::kFull) {
    for (const char* key : {"phi", "psi", "s"}) {
      if (r.has(key)) {
        r.fail(key,
               "applies to the reduced equations; the full model starts from initial.v "
               "and initial.S");
      }
    }
  }
  if (const auto v = r.pair("v")) init.v = *v;
  if (const auto s = r.pair("S")) init.S = *s;
  if (scene.equations == Equations::kFull) {
    r.finish();
    return;
  }

  if (scene.equations == Equations::kReduced && r.has("s")) {
    r.fail("s",
           "applies to equations = \"reduced-s\" only; \"reduced\" computes s from phi and psi");
  }
  if (tensorGiven) {
    // The reduced equations may start from a tensor state: take its polar view.
    for (const char* key : {"phi", "psi", "s"}) {
      if (r.has(key))
        r.fail(key, "give either initial.v and initial.S or the polar angles, not both");
    }
    model::PolarView view;
    const model::PolarState polar = view(init.v[0], init.v[1], init.S[0], init.S[1]);
    init.phi = polar.phi;
    init.psi = polar.psi;
    init.s = polar.s;
  }
  init.phi = r.number("phi").value_or(init.phi);
  init.psi = r.number("psi").value_or(init.psi);
  if (scene.equations == Equations::kReducedS) {
    init.s = boundedBelow(r, "s", init.s, false, " (eqs A1.3 and 3-2.33 divide by s)");
    if (!(init.s > 0.0)) {
      r.fail(r.has("v") ? "v" : "S",
             "the polar view of this state has s = 0, where the "
             "three-variable equations are singular");
    }
  }
  r.finish();
}

void readInitial(TableReader r, Scene& scene) {
  InitialConditions init = scene.initial;
  readInitialInto(std::move(r), scene, init);
  scene.initial = init;
}

void readPortrait(TableReader r, Scene& scene) {
  PortraitSettings& p = scene.portrait;
  for (TableReader& entry : r.tableArray("initial")) {
    // Unset keys take the defaults, not the scene's [initial].
    InitialConditions init;
    readInitialInto(std::move(entry), scene, init);
    p.initial.push_back(init);
  }
  p.directionField = r.boolean("direction_field").value_or(p.directionField);
  p.nullclines = r.boolean("nullclines").value_or(p.nullclines);
  p.fixedPoints = r.boolean("fixed_points").value_or(p.fixedPoints);
  p.width = integerIn(r, "width", p.width, 16, kMaxImageSide);
  p.height = integerIn(r, "height", p.height, 16, kMaxImageSide);
  r.finish();
}

void readIntegrator(TableReader r, Scene& scene) {
  IntegratorSettings& in = scene.integrator;
  if (const auto method = r.string("method")) {
    if (*method == "dopri5")
      in.method = Method::kDopri5;
    else if (*method == "rk4")
      in.method = Method::kRk4;
    else
      r.fail("method", "expected \"dopri5\" or \"rk4\", got " + inQuotes(*method));
  }
  in.dt = boundedBelow(r, "dt", in.dt, false);
  in.rtol = boundedBelow(r, "rtol", in.rtol, false);
  // Below a few hundred ulps no step can meet the tolerance in double precision.
  if (in.rtol < 1e-14)
    r.fail("rtol", "must be at least 1e-14 (double precision), got " + show(in.rtol));
  in.atol = boundedBelow(r, "atol", in.atol, false);
  r.finish();
}

void readRender(TableReader r, Scene& scene) {
  RenderSettings& rs = scene.render;
  rs.width = integerIn(r, "width", rs.width, 16, kMaxImageSide);
  rs.height = integerIn(r, "height", rs.height, 16, kMaxImageSide);
  rs.fps = boundedBelow(r, "fps", rs.fps, false);
  rs.speed = boundedBelow(r, "speed", rs.speed, false);
  if (const auto aa = r.string("antialias")) {
    if (*aa == "analytic")
      rs.antialias = Antialias::kAnalytic;
    else if (*aa == "msaa4")
      rs.antialias = Antialias::kMsaa4;
    else if (*aa == "none")
      rs.antialias = Antialias::kNone;
    else
      r.fail("antialias", "expected \"analytic\", \"msaa4\" or \"none\", got " + inQuotes(*aa));
  }
  if (const auto camera = r.string("camera")) {
    if (*camera == "follow")
      rs.camera = CameraMode::kFollow;
    else if (*camera == "fit")
      rs.camera = CameraMode::kFit;
    else
      r.fail("camera", "expected \"follow\" or \"fit\", got " + inQuotes(*camera));
  }
  rs.view = boundedBelow(r, "view", rs.view, false);
  rs.trail = boundedBelow(r, "trail", rs.trail, true);
  rs.bodyRadius = boundedBelow(r, "body_radius", rs.bodyRadius, false);
  rs.deformationScale = boundedBelow(r, "deformation_scale", rs.deformationScale, true);
  rs.velocityScale = boundedBelow(r, "velocity_scale", rs.velocityScale, true);
  rs.grid = r.boolean("grid").value_or(rs.grid);
  rs.labels = r.boolean("labels").value_or(rs.labels);
  rs.pngLevel = integerIn(r, "png_level", rs.pngLevel, 0, 9);
  if (const auto layout = r.string("layout")) {
    if (*layout == "particle")
      rs.layout = Layout::kParticle;
    else if (*layout == "portrait")
      rs.layout = Layout::kPortrait;
    else if (*layout == "both")
      rs.layout = Layout::kBoth;
    else
      r.fail("layout", "expected \"particle\", \"portrait\" or \"both\", got " + inQuotes(*layout));
  }
  r.finish();
}

void readTime(TableReader r, Scene& scene) {
  scene.time.transient = boundedBelow(r, "transient", scene.time.transient, true);
  scene.time.duration = boundedBelow(r, "duration", scene.time.duration, true);
  r.finish();
}

toml::table parseDocument(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(SourceLocation::of(e.source(), path), "",
                     "TOML syntax: " + std::string(e.description()));
  }
}

}  // namespace

std::string_view toString(Equations e) {
  switch (e) {
    case Equations::kFull:
      return "full";
    case Equations::kReduced:
      return "reduced";
    case Equations::kReducedS:
      return "reduced-s";
  }
  return "?";
}

std::string_view toString(Method m) { return m == Method::kRk4 ? "rk4" : "dopri5"; }

std::string_view toString(Antialias a) {
  switch (a) {
    case Antialias::kAnalytic:
      return "analytic";
    case Antialias::kMsaa4:
      return "msaa4";
    case Antialias::kNone:
      return "none";
  }
  return "?";
}

std::string_view toString(CameraMode c) { return c == CameraMode::kFit ? "fit" : "follow"; }

std::string_view toString(Layout l) {
  switch (l) {
    case Layout::kParticle:
      return "particle";
    case Layout::kPortrait:
      return "portrait";
    case Layout::kBoth:
      return "both";
  }
  return "?";
}

Scene sceneFromDocument(toml::table document, const std::string& path) {
  Scene scene;
  scene.path = path;
  {
    TableReader root(&document, "", SourceLocation{path, 1, 1});
    scene.title = root.string("title").value_or("");
    // The model comes first: which initial keys apply depends on its equations.
    readModel(root.table("model"), scene);
    readInitial(root.table("initial"), scene);
    readIntegrator(root.table("integrator"), scene);
    readTime(root.table("time"), scene);
    readRender(root.table("render"), scene);
    readPortrait(root.table("portrait"), scene);
    root.finish();
  }
  scene.document = std::move(document);
  return scene;
}

Scene parseScene(std::string_view text, const std::string& path,
                 const std::vector<Override>& overrides) {
  toml::table document = parseDocument(text, path);
  for (const Override& o : overrides) applyOverride(document, o);
  return sceneFromDocument(std::move(document), path);
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(SourceLocation{path, 0, 0}, "", "is a folder, not a scene file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path, 0, 0}, "",
                     std::string("cannot read the scene file: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path, overrides);
}

}  // namespace spp::scene
