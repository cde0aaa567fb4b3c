#include "scene/sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/parameter_list.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/table_reader.h"
#include "scene/toml_document.h"
#include "util/number_text.h"

namespace spp::scene {
namespace {

std::string keyNames() {
  std::string out;
  const std::vector<SweepKey>& keys = sweepKeys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0) out += i + 1 == keys.size() ? " or " : ", ";
    out += keys[i].name;
  }
  return out;
}

SweepAxis readAxis(TableReader& sweep, const char* name) {
  TableReader axis = sweep.table(name);
  if (!sweep.has(name))
    throw InputError(sweep.locationOf(name), sweep.dotted(name), "required key is missing");
  SweepAxis a;
  const auto key = axis.string("key");
  if (!key) throw InputError(sweep.locationOf(name), axis.dotted("key"), "required key is missing");
  bool known = false;
  for (const SweepKey& k : sweepKeys()) {
    if (k.name == *key) {
      a.key = k;
      known = true;
    }
  }
  if (!known) {
    std::string hint;
    for (const SweepKey& k : sweepKeys()) {
      if (editDistance(k.name, *key) <= 2) hint = "; did you mean \"" + k.name + "\"?";
    }
    axis.fail("key", "expected " + keyNames() + ", got \"" + *key + "\"" + hint);
  }
  a.from = axis.requiredNumber("from");
  a.to = axis.requiredNumber("to");
  const auto steps = axis.integer("steps");
  if (!steps)
    throw InputError(sweep.locationOf(name), axis.dotted("steps"), "required key is missing");
  if (*steps < 1 || *steps > 100000)
    axis.fail("steps", "must be from 1 to 100000, got " + std::to_string(*steps));
  a.steps = static_cast<int>(*steps);
  axis.finish();
  return a;
}

// Every value of the axis in range, at the base's other parameters: each
// parameter's range is its own, so the axes can be checked one by one.
void checkAxis(const SweepAxis& axis, const model::Parameters& base, const TableReader& sweep,
               const char* name) {
  for (int i = 0; i < axis.steps; ++i) {
    model::Parameters p = base;
    p.*(axis.key.member) = axis.value(i);
    if (const auto problem = parameterProblem(p)) {
      std::ostringstream message;
      message << axis.key.name << " = " << axis.value(i) << " at step " << i + 1 << " of "
              << axis.steps << ": " << problem->message;
      throw InputError(sweep.locationOf(name), sweep.dotted(name), message.str());
    }
  }
}

std::string number(double x) { return util::numberText(x); }

bool within(double v, const SweepAxis& axis) {
  return v >= std::min(axis.from, axis.to) && v <= std::max(axis.from, axis.to);
}

// One [[diagram.follow]] entry: its start inside the grid, where the sweep's
// runs are (its parameters checked as theirs are), and its line followed in
// the full equations, which lines of special points are computed in.
FollowedLine readFollowedLine(TableReader entry, const Sweep& s) {
  FollowedLine f;
  if (s.isScan()) entry.fail("point", "lines of special points are drawn on a two-parameter "
                                      "diagram; this sweep is a scan (no y axis)");
  const std::optional<FollowedPoint> point = entry.enumeration("point", kFollowedPointNames);
  if (!point) throw InputError(entry.locationOf(""), entry.dotted("point"), "required key is missing");
  f.point = *point;
  const std::optional<analysis::Motion> of = entry.enumeration("of", kFollowedMotionNames);
  if (!of) throw InputError(entry.locationOf(""), entry.dotted("of"), "required key is missing");
  f.of = *of;
  const std::optional<Eigen::Vector2d> at = entry.pair("at");
  if (!at) throw InputError(entry.locationOf(""), entry.dotted("at"), "required key is missing");
  if (!within((*at)[0], s.x) || !within((*at)[1], *s.y)) {
    entry.fail("at", "must lie on the diagram: " + s.x.key.name + " from " + number(s.x.from) +
                         " to " + number(s.x.to) + ", " + s.y->key.name + " from " +
                         number(s.y->from) + " to " + number(s.y->to));
  }
  f.x = (*at)[0];
  f.y = (*at)[1];
  f.toward = entry.requiredNumber("toward");
  if (!within(f.toward, *s.y) || f.toward == f.y) {
    entry.fail("toward", "must be another value of " + s.y->key.name + " on the diagram (from " +
                             number(s.y->from) + " to " + number(s.y->to) + "), not at's " +
                             number(f.y));
  }
  if (s.base.run.equations != simulation::Equations::kFull) {
    entry.fail("point", "lines of special points are followed in the full equations; this "
                        "sweep's base uses the reduced ones");
  }
  f.label = entry.string("label").value_or(std::string(analysis::toString(f.of)) + " " +
                                           std::string(util::nameOf(kFollowedPointNames, f.point)) +
                                           " (continuation)");
  f.whereOf = entry.locationOf("of");
  f.keyOf = entry.dotted("of");
  f.wherePoint = entry.locationOf("point");
  f.keyPoint = entry.dotted("point");
  entry.finish();
  return f;
}

}  // namespace

double SweepAxis::value(int i) const {
  if (i <= 0 || steps == 1) return from;
  if (i >= steps - 1) return to;
  const double exact = (from * (steps - 1 - i) + to * i) / (steps - 1);
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", exact);
  return std::strtod(text, nullptr);
}

const std::vector<SweepKey>& sweepKeys() {
  static const std::vector<SweepKey> keys = [] {
    std::vector<SweepKey> out;
    for (const model::ParameterInfo& info : model::kModelParameters)
      out.push_back(
          {.name = "model." + std::string(info.key), .member = info.member, .label = info.symbol});
    return out;
  }();
  return keys;
}

namespace {
Sweep sweepFromDocument(toml::table doc, const std::string& path,
                        const std::vector<Override>& overrides);
}  // namespace

bool isSweepFile(const std::string& path) {
  try {
    return readToml(path, "sweep file").contains("sweep");
  } catch (const InputError&) {
    return false;
  }
}

Sweep loadSweep(const std::string& path, const std::vector<Override>& overrides) {
  return sweepFromDocument(readToml(path, "sweep file"), path, overrides);
}

Sweep parseSweep(std::string_view text, const std::string& path,
                 const std::vector<Override>& overrides) {
  return sweepFromDocument(parseToml(text, path), path, overrides);
}

namespace {
Sweep sweepFromDocument(toml::table doc, const std::string& path,
                        const std::vector<Override>& overrides) {
  // A scene given where a sweep was asked for: say which it is, and the form of a sweep.
  if (!doc.contains("sweep") && !doc.contains("base") &&
      (doc.contains("model") || doc.contains("initial") || doc.contains("render"))) {
    const char* section = doc.contains("model")     ? "model"
                          : doc.contains("initial") ? "initial"
                                                    : "render";
    throw InputError(sourceLocation(doc.get(section)->source(), path), section,
                     "is a scene file, not a sweep: a sweep names its scene and axes, as in "
                     "base = \"zigzag1.toml\" and [sweep] x = { key = \"model.gamma\", from = 0.5, "
                     "to = 4.0, steps = 8 } (docs/sweep-format.md)");
  }
  // An override of a sweep sets a key of the sweep file: one of the scene's
  // sections is named with the way to reach it.
  for (const Override& o : overrides) {
    const std::string section = o.key.substr(0, o.key.find('.'));
    static const std::set<std::string, std::less<>> kSweepKeys = {
        "base", "title", "sweep", "time", "integrator", "basins", "diagram"};
    if (!kSweepKeys.contains(section)) {
      throw InputError(
          SourceLocation{.origin = o.origin.empty() ? "--set " + o.key : o.origin}, o.key,
          "a sweep file has no [" + section +
              "]: --set sets the sweep's own keys "
              "(base, title, sweep.*, time.*, integrator.*, basins.*, diagram.*); a key "
              "of the scene is set in the base scene, or made an axis (sweep.x.key)");
    }
    applyOverride(doc, o);
  }
  Sweep s;
  s.path = path;
  TableReader root(&doc, "", SourceLocation{.origin = path, .line = 1, .column = 1});
  root.expectOnly({"base", "title", "sweep", "time", "integrator", "basins", "diagram"});
  const auto base = root.string("base");
  if (!base)
    throw InputError(SourceLocation{.origin = path, .line = 1, .column = 1}, "base",
                     "required key is missing");
  s.title = root.string("title").value_or("");
  s.basePath = (std::filesystem::path(path).parent_path() / *base).lexically_normal().string();
  std::error_code error;
  if (!std::filesystem::exists(s.basePath, error)) {
    root.fail("base", "no scene file " + s.basePath + (error ? " (" + error.message() + ")" : ""));
  }
  toml::table baseDoc = readToml(s.basePath, "scene file");
  // [time], [integrator] and [basins] of the sweep override the base scene's;
  // the nodes are moved, so that their errors name the sweep file.
  for (const char* section : {"time", "integrator", "basins"}) {
    if (!root.has(section)) continue;
    root.table(section);
    toml::table* into = baseDoc[section].as_table();
    if (!into) {
      baseDoc.insert(section, toml::table{});
      into = baseDoc[section].as_table();
    }
    for (auto&& [key, value] : *doc[section].as_table()) {
      value.visit([&, k = key](auto&& node) { into->insert_or_assign(k, std::move(node)); });
    }
  }
  s.base = sceneFromDocument(std::move(baseDoc), s.basePath);
  {
    TableReader sweep = root.table("sweep");
    if (!root.has("sweep"))
      throw InputError(SourceLocation{.origin = path, .line = 1, .column = 1}, "sweep",
                       "required table is missing");
    s.x = readAxis(sweep, "x");
    checkAxis(s.x, s.base.run.parameters, sweep, "x");
    if (sweep.has("y")) {
      s.y = readAxis(sweep, "y");
      checkAxis(*s.y, s.base.run.parameters, sweep, "y");
    }
    s.measure = sweep.enumeration("measure", analysis::kMeasureNames).value_or(s.measure);
    s.continuation = sweep.boolean("continuation").value_or(s.continuation);
    s.start = sweep.numbers("start").value_or(s.start);
    if (sweep.isTable("initial")) {
      // { random = N, seed = S }: N states drawn from the base's [basins] box.
      TableReader draw = sweep.table("initial");
      const auto n = draw.integer("random");
      if (!n)
        throw InputError(sweep.locationOf("initial"), "sweep.initial.random",
                         "required key is missing");
      if (*n < 1 || *n > 10000)
        draw.fail("random", "must be from 1 to 10000, got " + std::to_string(*n));
      const std::int64_t seed = draw.integer("seed").value_or(1);
      if (seed < 0) draw.fail("seed", "must be >= 0, got " + std::to_string(seed));
      draw.finish();
      s.initial = simulation::drawInitialStates(s.base.basins.box, s.base.run.equations, *n,
                                                static_cast<std::uint64_t>(seed));
    } else {
      for (TableReader& entry : sweep.tableArray("initial")) {
        s.initial.push_back(readInitialState(std::move(entry), s.base.run.equations, {}));
      }
    }
    // Every run's classification is held until the table is written.
    const double runs = static_cast<double>(s.x.steps) * s.rows() * s.initialCount();
    if (!(runs <= kMaxSweepRuns)) {
      const char* key = s.y ? "y" : "x";
      throw InputError(sweep.locationOf(key), sweep.dotted(key),
                       "the grid has " + formatCount(runs) +
                           " runs (points times initial states), more than " +
                           formatCount(kMaxSweepRuns));
    }
    sweep.finish();
  }
  {
    TableReader diagram = root.table("diagram");
    s.lines = diagram.enumerationArray("lines", kReducedLineNames).value_or(s.lines);
    if (!s.lines.empty() && s.isScan()) {
      diagram.fail("lines",
                   "computed lines are drawn on a two-parameter diagram; this sweep is a "
                   "scan (no y axis)");
    }
    for (TableReader& entry : diagram.tableArray("follow")) {
      s.follow.push_back(readFollowedLine(std::move(entry), s));
    }
    diagram.finish();
  }
  root.finish();
  return s;
}
}  // namespace

simulation::RunSpec Sweep::runAtValues(double xValue, double yValue, std::size_t init) const {
  simulation::RunSpec run = base.run;
  run.parameters.*(x.key.member) = xValue;
  if (y) run.parameters.*(y->key.member) = yValue;
  if (!initial.empty()) run.initial = initial[init];
  if (const auto problem = parameterProblem(run.parameters)) {
    throw std::invalid_argument("a point between valid grid points is out of range: " +
                                problem->message);
  }
  return run;
}

simulation::RunSpec Sweep::runAt(int i, int k, std::size_t init) const {
  return runAtValues(x.value(i), y ? y->value(k) : 0.0, init);
}

}  // namespace spp::scene
