#include "scene/sweep.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/input_error.h"
#include "scene/scene_loader.h"
#include "scene/table_reader.h"

namespace spp::scene {
namespace {

toml::table parseFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(SourceLocation{path, 0, 0}, "", "is a folder, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return toml::parse(text.str(), path);
  } catch (const toml::parse_error& e) {
    throw InputError(SourceLocation::of(e.source(), path), "",
                     "TOML syntax: " + std::string(e.description()));
  }
}

SweepAxis readAxis(TableReader& sweep, const char* name) {
  TableReader axis = sweep.table(name);
  if (!sweep.has(name))
    throw InputError(sweep.locationOf(name), sweep.dotted(name), "required key is missing");
  SweepAxis a;
  const auto key = axis.string("key");
  if (!key) throw InputError(sweep.locationOf(name), axis.dotted("key"), "required key is missing");
  a.key = *key;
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

void setPath(toml::table& doc, const std::string& dotted, double value) {
  applyOverride(doc, Override{dotted, [&] {
                                char buffer[40];
                                std::snprintf(buffer, sizeof buffer, "%.17g", value);
                                std::string s = buffer;
                                // TOML needs a decimal point or exponent for a float.
                                if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
                                return s;
                              }()});
}

}  // namespace

Sweep loadSweep(const std::string& path, const std::vector<Override>& overrides) {
  toml::table doc = parseFile(path);
  for (const Override& o : overrides) applyOverride(doc, o);
  Sweep s;
  s.path = path;
  TableReader root(&doc, "", SourceLocation{path, 1, 1});
  const auto base = root.string("base");
  if (!base) throw InputError(SourceLocation{path, 1, 1}, "base", "required key is missing");
  s.title = root.string("title").value_or("");
  s.basePath = (std::filesystem::path(path).parent_path() / *base).lexically_normal().string();
  if (!std::filesystem::exists(s.basePath)) root.fail("base", "no scene file " + s.basePath);
  s.base = parseFile(s.basePath);
  {
    TableReader sweep = root.table("sweep");
    if (!root.has("sweep"))
      throw InputError(SourceLocation{path, 1, 1}, "sweep", "required table is missing");
    s.x = readAxis(sweep, "x");
    if (sweep.has("y")) {
      s.y = readAxis(sweep, "y");
    } else {
      s.y = SweepAxis{};
    }
    if (const auto measure = sweep.string("measure")) {
      static const char* const known[] = {"omega_over_omega0", "eta", "v_mean", "s_mean", "period"};
      if (std::find(std::begin(known), std::end(known), *measure) == std::end(known)) {
        sweep.fail("measure", "expected omega_over_omega0, eta, v_mean, s_mean or period, got \"" +
                                  *measure + "\"");
      }
      s.measure = *measure;
    }
    s.continuation = sweep.boolean("continuation").value_or(s.continuation);
    s.start = sweep.number("start");
    sweep.tableArray("initial");  // tables or an error naming the element
    if (const toml::array* list = doc["sweep"]["initial"].as_array()) {
      for (const toml::node& n : *list) s.initial.push_back(*n.as_table());
    }
    sweep.finish();
  }
  // [time] and [integrator] of the sweep override the base scene's.
  for (const char* section : {"time", "integrator"}) {
    if (root.has(section)) {
      root.table(section);
      toml::table* into = s.base[section].as_table();
      if (!into) {
        s.base.insert(section, toml::table{});
        into = s.base[section].as_table();
      }
      for (auto&& [key, value] : *doc[section].as_table()) into->insert_or_assign(key, value);
    }
  }
  root.finish();
  // Validate the axes' keys and the initial states once, at the first point.
  for (std::size_t init = 0; init < s.initialCount(); ++init) s.sceneAt(0, 0, init);
  return s;
}

Scene Sweep::sceneAt(int i, int k, std::size_t init) const {
  toml::table doc = base;
  setPath(doc, x.key, x.value(i));
  if (!isScan()) setPath(doc, y.key, y.value(k));
  if (!initial.empty()) doc.insert_or_assign("initial", initial[init]);
  return sceneFromDocument(std::move(doc), basePath);
}

}  // namespace spp::scene
