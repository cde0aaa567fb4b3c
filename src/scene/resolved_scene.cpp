#include "scene/resolved_scene.h"

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "model/parameter_list.h"
#include "output/json_writer.h"
#include "util/number_text.h"

namespace spp::scene {
namespace {

// The scene as a tree of plain values, written by both formatters.
struct Field;
using Table = std::vector<Field>;
using Value =
    std::variant<double, std::int64_t, bool, std::string, Eigen::Vector2d, std::vector<Table>>;
struct Field {
  std::string key;
  Value value;
};
struct Section {
  std::string name;  // empty: the top of the file
  Table fields;
};

std::string number(double x) {
  std::string s = util::exactNumberText(x);
  // TOML tells a float from an integer by its point or exponent.
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

Table initialFields(const simulation::InitialState& init, simulation::Equations equations) {
  Table t = {{"position", init.position}};
  if (equations == simulation::Equations::kFull) {
    t.push_back({"v", init.v});
    t.push_back({"S", init.S});
  } else {
    t.push_back({"phi", init.phi});
    t.push_back({"psi", init.psi});
    if (equations == simulation::Equations::kReducedS) t.push_back({"s", init.s});
  }
  return t;
}

std::vector<Section> sectionsOf(const Scene& s) {
  const simulation::RunSpec& run = s.run;
  const model::Parameters& p = run.parameters;
  Table model = {
      {"equations", std::string(util::nameOf(simulation::kEquationNames, run.equations))}};
  for (const model::ParameterInfo& info : model::kModelParameters)
    model.push_back({std::string(info.key), info.of(p)});
  const RenderSettings& r = s.render;
  const frame::ParticleStyle& ps = r.particle;
  std::vector<Table> portraitInitial;
  for (const simulation::InitialState& i : s.portrait.initial)
    portraitInitial.push_back(initialFields(i, run.equations));
  Table portrait = {{"initial", portraitInitial},
                    {"direction_field", s.portrait.elements.directionField},
                    {"nullclines", s.portrait.elements.nullclines},
                    {"fixed_points", s.portrait.elements.fixedPoints},
                    {"aspect", s.portrait.elements.aspect}};
  // A side in pixels as the integer it was, a length as its text; unset: absent.
  for (const auto& [key, side] :
       {std::pair{"width", &s.portrait.width}, std::pair{"height", &s.portrait.height}}) {
    if (!*side) continue;
    if ((*side)->physical) {
      portrait.push_back({key, (*side)->text});
    } else {
      portrait.push_back({key, static_cast<std::int64_t>((*side)->value)});
    }
  }
  return {
      {"", {{"title", s.title}}},
      {"model", model},
      {"initial", initialFields(run.initial, run.equations)},
      {"integrator",
       {{"method", std::string(util::nameOf(simulation::kMethodNames, run.integrator.method))},
        {"dt", run.integrator.dt},
        {"rtol", run.integrator.rtol},
        {"atol", run.integrator.atol}}},
      {"time", {{"transient", run.time.transient}, {"duration", run.time.duration}}},
      {"render",
       {{"width", std::int64_t{r.width}},
        {"height", std::int64_t{r.height}},
        {"fps", r.fps},
        {"speed", r.speed},
        {"antialias", std::string(util::nameOf(render::kAntialiasNames, r.antialias))},
        {"camera", std::string(util::nameOf(frame::kCameraNames, ps.camera))},
        {"view", ps.view},
        {"trail", ps.trail},
        {"body_radius", ps.bodyRadius},
        {"deformation_scale", ps.deformationScale},
        {"velocity_scale", ps.velocityScale},
        {"grid", ps.grid},
        {"labels", ps.labels},
        {"png_level", std::int64_t{r.pngLevel}},
        {"layout", std::string(util::nameOf(frame::kLayoutNames, r.layout))}}},
      {"basins",
       {{"samples", s.basins.samples},
        {"seed", s.basins.seed},
        {"v", s.basins.box.v},
        {"S", s.basins.box.S},
        {"phi", s.basins.box.phi},
        {"psi", s.basins.box.psi},
        {"s", s.basins.box.s}}},
      {"portrait", portrait},
  };
}

std::string tomlString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string tomlValue(const Value& v);

std::string tomlInline(const Table& t) {
  std::string out = "{ ";
  for (std::size_t i = 0; i < t.size(); ++i)
    out += (i ? ", " : "") + t[i].key + " = " + tomlValue(t[i].value);
  return out + " }";
}

std::string tomlValue(const Value& v) {
  struct Visit {
    std::string operator()(double x) const { return number(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return tomlString(x); }
    std::string operator()(const Eigen::Vector2d& x) const {
      return "[" + number(x[0]) + ", " + number(x[1]) + "]";
    }
    std::string operator()(const std::vector<Table>& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + tomlInline(list[i]);
      return out + "]";
    }
  };
  return std::visit(Visit{}, v);
}

std::string jsonValue(const Value& v);

std::string jsonTable(const Table& t) {
  output::JsonObject o;
  for (const Field& f : t) o.raw(f.key, jsonValue(f.value));
  return o.str();
}

std::string jsonValue(const Value& v) {
  struct Visit {
    std::string operator()(double x) const { return output::JsonObject::number(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return output::JsonObject::quoted(x); }
    std::string operator()(const Eigen::Vector2d& x) const {
      return "[" + output::JsonObject::number(x[0]) + ", " + output::JsonObject::number(x[1]) + "]";
    }
    std::string operator()(const std::vector<Table>& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + jsonTable(list[i]);
      return out + "]";
    }
  };
  return std::visit(Visit{}, v);
}

}  // namespace

std::string resolvedSceneToml(const Scene& scene) {
  std::string out;
  for (const Section& section : sectionsOf(scene)) {
    if (!section.name.empty()) out += "\n[" + section.name + "]\n";
    for (const Field& f : section.fields) out += f.key + " = " + tomlValue(f.value) + "\n";
  }
  return out;
}

std::string resolvedSceneJson(const Scene& scene) {
  output::JsonObject o;
  for (const Section& section : sectionsOf(scene)) {
    if (section.name.empty()) {
      for (const Field& f : section.fields) o.raw(f.key, jsonValue(f.value));
    } else {
      o.raw(section.name, jsonTable(section.fields));
    }
  }
  return o.str();
}

}  // namespace spp::scene
