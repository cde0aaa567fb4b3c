#include "scene/scene_loader.h"

#include <cmath>
#include <sstream>

#include "model/parameter_list.h"
#include "model/polar_view.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/table_reader.h"
#include "scene/toml_document.h"
#include "simulation/run_spec.h"

namespace spp::scene {
namespace {

using simulation::Equations;

std::string show(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// A number in its documented range (scene/limits.h), with its default.
double inRange(TableReader& r, std::string_view key, double fallback, const Range& range,
               const std::string& why = "") {
  const std::optional<double> value = r.number(key);
  if (!value) return fallback;
  if (const auto problem = rangeProblem(*value, range)) r.fail(key, *problem + why);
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

int imageSide(TableReader& r, std::string_view key, int fallback) {
  return integerIn(r, key, fallback, kMinImageSide, kMaxImageSide);
}

void readModel(TableReader r, simulation::RunSpec& run) {
  run.equations = r.enumeration("equations", simulation::kEquationNames).value_or(run.equations);
  model::Parameters& p = run.parameters;
  for (const model::ParameterInfo& info : model::kModelParameters) {
    info.of(p) =
        info.required ? r.requiredNumber(info.key) : r.number(info.key).value_or(info.of(p));
  }
  if (const auto problem = parameterProblem(p)) r.fail(problem->key, problem->message);
  r.finish();
}

void readPortrait(TableReader r, Scene& scene) {
  PortraitSettings& p = scene.portrait;
  for (TableReader& entry : r.tableArray("initial")) {
    // Unset keys take the defaults, not the scene's [initial].
    p.initial.push_back(readInitialState(std::move(entry), scene.run.equations, {}));
  }
  frame::PortraitElements& show = p.elements;
  show.directionField = r.boolean("direction_field").value_or(show.directionField);
  show.nullclines = r.boolean("nullclines").value_or(show.nullclines);
  show.fixedPoints = r.boolean("fixed_points").value_or(show.fixedPoints);
  if (const auto aspect = r.number("aspect")) {
    if (const auto problem = rangeProblem(*aspect, kPlotAspect)) r.fail("aspect", *problem);
    show.aspect = *aspect;
  }
  p.width = r.figureLength("width");
  p.height = r.figureLength("height");
  r.finish();
}

// A [lo, hi] range of a box's coordinate, lo < hi, within the scene's ranges.
Eigen::Vector2d rangeIn(TableReader& r, std::string_view key, const Eigen::Vector2d& fallback,
                        double limit) {
  const std::optional<Eigen::Vector2d> value = r.pair(key);
  if (!value) return fallback;
  if (!((*value)[0] < (*value)[1]))
    r.fail(key, "expected [lo, hi] with lo < hi, got [" + show((*value)[0]) + ", " +
                    show((*value)[1]) + "]");
  if (std::abs((*value)[0]) > limit || std::abs((*value)[1]) > limit)
    r.fail(key, "must lie within [-" + show(limit) + ", " + show(limit) + "]");
  return *value;
}

void readBasins(TableReader r, BasinSettings& b) {
  if (const auto n = r.integer("samples")) {
    if (*n < 1 || *n > kMaxBasinSamples)
      r.fail("samples",
             "must be from 1 to " + formatCount(kMaxBasinSamples) + ", got " + std::to_string(*n));
    b.samples = *n;
  }
  if (const auto seed = r.integer("seed")) {
    if (*seed < 0) r.fail("seed", "must be >= 0, got " + std::to_string(*seed));
    b.seed = *seed;
  }
  simulation::InitialBox& box = b.box;
  box.v = rangeIn(r, "v", box.v, 100.0);
  box.S = rangeIn(r, "S", box.S, 100.0);
  box.phi = rangeIn(r, "phi", box.phi, 1e3);
  box.psi = rangeIn(r, "psi", box.psi, 1e3);
  box.s = rangeIn(r, "s", box.s, 100.0);
  if (!(box.s[0] > 0.0)) r.fail("s", "must be > 0 (Eqs. 31 and 63 divide by s)");
  r.finish();
}

void readIntegrator(TableReader r, simulation::IntegratorSettings& in) {
  in.method = r.enumeration("method", simulation::kMethodNames).value_or(in.method);
  in.dt = inRange(r, "dt", in.dt, kStep);
  in.rtol = inRange(r, "rtol", in.rtol, {0.0, kRelativeTolerance.hi, true, kRelativeTolerance.why});
  // Below a few hundred ulps no step can meet the tolerance in double precision.
  if (in.rtol < kRelativeTolerance.lo)
    r.fail("rtol", "must be at least 1e-14 (double precision), got " + show(in.rtol));
  in.atol = inRange(r, "atol", in.atol, kAbsoluteTolerance);
  r.finish();
}

void readRender(TableReader r, RenderSettings& rs) {
  rs.width = imageSide(r, "width", rs.width);
  rs.height = imageSide(r, "height", rs.height);
  rs.fps = inRange(r, "fps", rs.fps, kFps);
  rs.speed = inRange(r, "speed", rs.speed, kSpeed);
  rs.antialias = r.enumeration("antialias", render::kAntialiasNames).value_or(rs.antialias);
  frame::ParticleStyle& ps = rs.particle;
  ps.camera = r.enumeration("camera", frame::kCameraNames).value_or(ps.camera);
  ps.view = inRange(r, "view", ps.view, kView);
  ps.trail = inRange(r, "trail", ps.trail, kTrail);
  ps.bodyRadius = inRange(r, "body_radius", ps.bodyRadius, kBodyRadius);
  ps.deformationScale = inRange(r, "deformation_scale", ps.deformationScale, kDeformationScale);
  ps.velocityScale = inRange(r, "velocity_scale", ps.velocityScale, kVelocityScale);
  ps.grid = r.boolean("grid").value_or(ps.grid);
  ps.labels = r.boolean("labels").value_or(ps.labels);
  rs.pngLevel = integerIn(r, "png_level", rs.pngLevel, 0, 9);
  rs.layout = r.enumeration("layout", frame::kLayoutNames).value_or(rs.layout);
  r.finish();
}

// A fixed step over the whole run: the count in floating point, before any
// loop counts it.
void checkRk4Steps(const Scene& scene, const std::shared_ptr<KeyLocations>& locations) {
  const simulation::RunSpec& run = scene.run;
  if (run.integrator.method != simulation::Method::kRk4) return;
  const double steps = simulation::endTime(run) / run.integrator.dt;
  if (steps <= kMaxRk4Steps) return;
  const auto at = locations->find("integrator.dt");
  throw InputError(at != locations->end() ? at->second : SourceLocation{scene.path, 0, 0},
                   "integrator.dt",
                   "with transient + duration = " + show(simulation::endTime(run)) + " gives " +
                       formatCount(steps) + " rk4 steps, more than " + formatCount(kMaxRk4Steps) +
                       " (half a day); use method = \"dopri5\" or a larger dt");
}

void readTime(TableReader r, simulation::TimeSettings& time) {
  time.transient = inRange(r, "transient", time.transient, kTimeSpan);
  time.duration = inRange(r, "duration", time.duration, kTimeSpan);
  r.finish();
}

}  // namespace

simulation::InitialState readInitialState(TableReader r, Equations equations,
                                          simulation::InitialState init) {
  if (const auto position = r.pair("position")) init.position = *position;
  const bool tensorGiven = r.has("v") || r.has("S");
  if (equations == Equations::kFull) {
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
  if (equations == Equations::kFull) {
    r.finish();
    return init;
  }

  if (equations == Equations::kReduced && r.has("s")) {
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
  if (equations == Equations::kReducedS) {
    init.s = inRange(r, "s", init.s, {0.0, 1e6, true, "a deformation of order one"},
                     " (Eqs. 31 and 63 divide by s)");
    if (!(init.s > 0.0)) {
      r.fail(r.has("v") ? "v" : "S",
             "the polar view of this state has s = 0, where the "
             "three-variable equations are singular");
    }
  }
  r.finish();
  return init;
}

Scene sceneFromDocument(toml::table document, const std::string& path) {
  Scene scene;
  scene.path = path;
  {
    TableReader root(&document, "", SourceLocation{path, 1, 1});
    auto locations = std::make_shared<KeyLocations>();
    root.recordLocations(locations);
    // A misspelled section is named first, not as its missing keys.
    root.expectOnly(
        {"title", "model", "initial", "integrator", "time", "render", "portrait", "basins"});
    scene.title = root.string("title").value_or("");
    // The model comes first: which initial keys apply depends on its equations.
    if (!root.has("model")) {
      std::string required;
      for (const model::ParameterInfo& info : model::kModelParameters) {
        if (info.required) required += (required.empty() ? "" : " and ") + std::string(info.key);
      }
      throw InputError(SourceLocation{path, 1, 1}, "model",
                       "required section is missing: [model] with " + required);
    }
    readModel(root.table("model"), scene.run);
    scene.run.initial =
        readInitialState(root.table("initial"), scene.run.equations, scene.run.initial);
    readIntegrator(root.table("integrator"), scene.run.integrator);
    readTime(root.table("time"), scene.run.time);
    checkRk4Steps(scene, locations);
    readRender(root.table("render"), scene.render);
    readPortrait(root.table("portrait"), scene);
    readBasins(root.table("basins"), scene.basins);
    root.finish();
    scene.locations = std::move(*locations);
  }
  return scene;
}

Scene parseScene(std::string_view text, const std::string& path,
                 const std::vector<Override>& overrides) {
  toml::table document = parseToml(text, path);
  for (const Override& o : overrides) applyOverride(document, o);
  return sceneFromDocument(std::move(document), path);
}

Scene loadScene(const std::string& path, const std::vector<Override>& overrides) {
  toml::table document = readToml(path, "scene file");
  for (const Override& o : overrides) applyOverride(document, o);
  return sceneFromDocument(std::move(document), path);
}

}  // namespace spp::scene
