#include "scene/overrides.h"

#include <gtest/gtest.h>

#include "scene/input_error.h"
#include "scene/scene_loader.h"

namespace spp::scene {
namespace {

constexpr const char* kBase = "[model]\ngamma = 3.0\nkappa = 0.2\n";

Scene withOverrides(std::initializer_list<const char*> sets) {
  std::vector<Override> overrides;
  for (const char* s : sets) overrides.push_back(parseOverride(s));
  return parseScene(kBase, "base.toml", overrides);
}

TEST(Overrides, ReplaceAndAddKeysAndTables) {
  const Scene s = withOverrides({"model.g=0.5", "model.gamma=2", "initial.v=[0.3,0.0]",
                                 "time.duration=7.5", "title=\"tuned\""});
  EXPECT_EQ(s.run.parameters.g, 0.5);
  EXPECT_EQ(s.run.parameters.gamma, 2.0);
  EXPECT_EQ(s.run.initial.v, Eigen::Vector2d(0.3, 0.0));
  EXPECT_EQ(s.run.time.duration, 7.5);
  EXPECT_EQ(s.title, "tuned");
  // Where the values came from stays known, for errors found later.
  EXPECT_EQ(s.where("model.g").origin, "--set model.g") << "overridden keys name the override";
}

TEST(Overrides, LaterOverridesWin) {
  EXPECT_EQ(withOverrides({"model.g=0.5", "model.g=0.7"}).run.parameters.g, 0.7);
}

void expectOverrideError(std::initializer_list<const char*> sets, const char* origin,
                         const char* fragment) {
  try {
    withOverrides(sets);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().origin, origin) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Overrides, ErrorsNameTheOverride) {
  expectOverrideError({"model.kapa=1"}, "--set model.kapa", "unknown key");
  expectOverrideError({"model.kappa=-1"}, "--set model.kappa", "must be > 0");
  expectOverrideError({"model.kappa=\"1\""}, "--set model.kappa", "expected a number");
  expectOverrideError({"model.gamma=three"}, "--set model.gamma", "not a TOML value");
  expectOverrideError({"model.gamma.x=1"}, "--set model.gamma.x", "model.gamma is not a table");
  expectOverrideError({"gamma"}, "--set gamma", "expected KEY=VALUE");
  expectOverrideError({"=3"}, "--set =3", "expected KEY=VALUE");
  expectOverrideError({"model..g=3"}, "--set model..g", "dotted key");
}

}  // namespace
}  // namespace spp::scene
