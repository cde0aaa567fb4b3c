#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include "scene/input_error.h"

namespace spp::scene {
namespace {

constexpr const char* kSpecExample = R"(title = "Zigzag-1 under a gravity-like force"   # free text

[model]
equations = "full"
gamma = 3.0
kappa = 0.2
a = -1.0
b = -0.5
g = 0.8
h = 0.0

[initial]
v = [0.5, 0.1]
S = [0.1, 0.0]
position = [0.0, 0.0]

[integrator]
method = "dopri5"
dt = 1e-4
rtol = 1e-9
atol = 1e-12

[time]
transient = 500.0
duration = 100.0
)";

TEST(SceneLoader, ReadsTheSpecExample) {
  const Scene s = parseScene(kSpecExample, "spec.toml");
  EXPECT_EQ(s.title, "Zigzag-1 under a gravity-like force");
  EXPECT_EQ(s.run.equations, simulation::Equations::kFull);
  EXPECT_EQ(s.run.parameters.gamma, 3.0);
  EXPECT_EQ(s.run.parameters.kappa, 0.2);
  EXPECT_EQ(s.run.parameters.g, 0.8);
  EXPECT_EQ(s.run.initial.v, Eigen::Vector2d(0.5, 0.1));
  EXPECT_EQ(s.run.initial.S, Eigen::Vector2d(0.1, 0.0));
  EXPECT_EQ(s.run.integrator.method, simulation::Method::kDopri5);
  EXPECT_EQ(s.run.integrator.rtol, 1e-9);
  EXPECT_EQ(s.run.time.transient, 500.0);
  EXPECT_EQ(s.run.time.duration, 100.0);
}

TEST(SceneLoader, FillsDefaultsAndAcceptsIntegers) {
  const Scene s = parseScene("[model]\ngamma = 3\nkappa = 1\n", "min.toml");
  EXPECT_EQ(s.run.parameters.gamma, 3.0);
  EXPECT_EQ(s.run.parameters.a, -1.0);
  EXPECT_EQ(s.run.parameters.b, -0.5);
  EXPECT_EQ(s.run.parameters.g, 0.0);
  EXPECT_EQ(s.run.parameters.h, 0.0);
  EXPECT_EQ(s.run.integrator.method, simulation::Method::kDopri5);
  EXPECT_EQ(s.run.integrator.dt, 1e-4);
  // The default initial state lies on no symmetry axis.
  EXPECT_NE(s.run.initial.v[0], 0.0);
  EXPECT_NE(s.run.initial.v[1], 0.0);
  EXPECT_NE(s.run.initial.S[1], 0.0);
}

TEST(SceneLoader, ReducedEquationsTakeAnglesOrThePolarViewOfATensorState) {
  const Scene a = parseScene(
      "[model]\nequations = \"reduced-s\"\ngamma = 3\nkappa = 0.2\n[initial]\nphi = 0.5\n"
      "psi = 1.4\ns = 0.7\n",
      "r.toml");
  EXPECT_EQ(a.run.equations, simulation::Equations::kReducedS);
  EXPECT_EQ(a.run.initial.phi, 0.5);
  EXPECT_EQ(a.run.initial.psi, 1.4);
  EXPECT_EQ(a.run.initial.s, 0.7);
  const Scene b = parseScene(
      "[model]\nequations = \"reduced\"\ngamma = 3\nkappa = 0.2\n[initial]\nv = [0.0, 2.0]\n"
      "S = [-0.5, 0.0]\n",
      "r.toml");
  EXPECT_NEAR(b.run.initial.phi, 1.5707963267948966, 1e-15);  // v along +y
  EXPECT_NEAR(b.run.initial.psi, 0.0, 1e-15);                 // n along y too
}

struct BadScene {
  const char* text;
  int line;
  int column;
  const char* key;
  const char* fragment;
};

void PrintTo(const BadScene& b, std::ostream* os) { *os << b.key << " at line " << b.line; }

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, NamesFileLineColumnAndKey) {
  const BadScene& bad = GetParam();
  try {
    parseScene(bad.text, "bad.toml");
    FAIL() << "accepted:\n" << bad.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().origin, "bad.toml");
    EXPECT_EQ(e.where().line, bad.line) << e.what();
    if (bad.column > 0) {
      EXPECT_EQ(e.where().column, bad.column) << e.what();
    }
    EXPECT_EQ(e.key(), bad.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad.fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadSceneTest,
    testing::Values(
        BadScene{"[model]\ngamma = 3\nkapa = 0.2\nkappa = 1\n", 3, 1, "model.kapa", "unknown key"},
        BadScene{"[model]\ngamma = \"three\"\nkappa = 1\n", 2, 9, "model.gamma",
                 "expected a number"},
        BadScene{"[model]\ngamma = 3\nkappa = 0\n", 3, 9, "model.kappa", "must be > 0"},
        BadScene{"[model]\ngamma = 3\nkappa = -0.5\n", 3, 9, "model.kappa", "must be > 0"},
        BadScene{"[model]\ngamma = nan\nkappa = 1\n", 2, 9, "model.gamma", "finite"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\ng = inf\n", 4, 5, "model.g", "finite"},
        BadScene{"[model]\ngamma = 3\n", 1, 1, "model.kappa", "required key is missing"},
        BadScene{"title = \"x\"\n", 1, 1, "model", "required section is missing"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[integrator]\ndt = 0.0\n", 5, 6, "integrator.dt",
                 "must be > 0"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[integrator]\nmethod = \"euler\"\n", 5, 10,
                 "integrator.method", "\"dopri5\" or \"rk4\""},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[time]\nduration = -1\n", 5, 12, "time.duration",
                 "must be >= 0"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[time]\ntransient = -5.0\n", 5, 13,
                 "time.transient", "must be >= 0"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\nequations = \"fast\"\n", 4, 13, "model.equations",
                 "\"full\", \"reduced\" or \"reduced-s\""},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[initial]\nv = [1.0]\n", 5, 5, "initial.v",
                 "two numbers"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[initial]\nS = [1.0, true]\n", 5, 5, "initial.S",
                 "two numbers"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[initial]\nphi = 1.0\n", 5, 7, "initial.phi",
                 "reduced equations"},
        BadScene{"[model]\nequations = \"reduced\"\ngamma = 3\nkappa = 1\n[initial]\ns = 1.0\n", 6,
                 5, "initial.s", "reduced-s"},
        BadScene{"[model]\nequations = \"reduced-s\"\ngamma = 3\nkappa = 1\n[initial]\ns = 0\n", 6,
                 5, "initial.s", "must be > 0"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[rendr]\nfps = 30\n", 4, 2, "rendr",
                 "unknown section; did you mean [render]?"},
        BadScene{"[modle]\ngamma = 3\nkappa = 1\n", 1, 2, "modle",
                 "unknown section; did you mean [model]?"},
        BadScene{"[model]\ngamma = 3\nkapa = 1\n", 3, 1, "model.kapa",
                 "unknown key; did you mean \"kappa\"?"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\nwidht = 640\n", 5, 1, "render.widht",
                 "unknown key; did you mean \"width\"?"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\nwidth = 0\n", 5, 9, "render.width",
                 "from 16 to 16384"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\nwidth = 640.5\n", 5, 9, "render.width",
                 "expected an integer"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\nfps = 0\n", 5, 7, "render.fps",
                 "must be > 0"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\nantialias = \"ssaa\"\n", 5, 13,
                 "render.antialias", "\"analytic\", \"msaa4\" or \"none\""},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\ngrid = 1\n", 5, 8, "render.grid",
                 "true or false"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[render]\npng_level = 10\n", 5, 13,
                 "render.png_level", "from 0 to 9"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\ntitle = 5\n", 4, 1, "model.title", "unknown key"},
        BadScene{"title = 5\n[model]\ngamma = 3\nkappa = 1\n", 1, 9, "title", "expected a string"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\n[time]\nduration = 10 s\n", 5, 0, "",
                 "TOML syntax"},
        BadScene{"[model]\ngamma = 3\nkappa = 1\nmodel = 2\n[time\n", 5, 0, "", "TOML syntax"}),
    [](const testing::TestParamInfo<BadScene>& param) {
      std::string name = std::to_string(param.index) + "_" + param.param.key;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(SceneLoader, MissingFileIsAnInputError) {
  try {
    loadScene("/nonexistent/scene.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos);
  }
}

}  // namespace
}  // namespace spp::scene
