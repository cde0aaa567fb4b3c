#include "frame/particle_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "frame/body.h"
#include "frame/grid.h"
#include "frame/palette.h"
#include "frame/text_format.h"
#include "model/angles.h"
#include "support/frame_shapes.h"
#include "support/parameters.h"

namespace spp::frame {
namespace {

// What a particle view is drawn from: its style and caption, a 1280x720 frame.
struct Scene {
  ParticleStyle style;
  RunCaption caption{"test scene", test::params(3.0, 0.2, 1.2), simulation::Equations::kFull};
  ParticleViewInput input(const simulation::Sample& now, const Trail& trail,
                          std::optional<PathBounds> fit = std::nullopt) const {
    return {now, trail, style, caption, 1280, 720, fit};
  }
};

simulation::Sample sampleAt(double t, double x, double y) {
  simulation::Sample s;
  s.t = t;
  s.x = x;
  s.y = y;
  s.v1 = 1.2;
  s.v2 = -0.5;
  s.polar.v = std::hypot(s.v1, s.v2);
  s.polar.s = 1.1;
  s.polar.theta = 0.4;
  return s;
}

using test::shapesOf;

TEST(BodyShape, KeepsTheAreaAndElongatesWithS) {
  double lastAspect = 1.0;
  for (double s : {0.0, 0.3, 1.0, 2.5}) {
    const BodyShape b = bodyShape(s, 0.7, 0.45, 0.5);
    EXPECT_NEAR(b.semiMajor * b.semiMinor, 0.45 * 0.45, 1e-15) << "area pi R^2";
    const double aspect = b.semiMajor / b.semiMinor;
    EXPECT_NEAR(aspect, std::exp(0.5 * s), 1e-12);
    EXPECT_GE(aspect, lastAspect);
    lastAspect = aspect;
    EXPECT_EQ(b.angle, 0.7) << "the long axis is n";
  }
  EXPECT_EQ(bodyShape(2.0, 0.0, 1.0, 0.0).semiMajor, 1.0) << "scale 0: a circle";
}

TEST(ParticleView, BodyAxisAndArrowStandWhereTheStateSays) {
  Scene scene;
  scene.style.grid = false;
  Trail trail(30.0, 0.05);
  const simulation::Sample now = sampleAt(100.0, 3.0, -2.0);
  trail.push(now.t, {now.x, now.y});
  const View view = particleView(scene.input(now, trail), {0, 0, 1280, 720});

  const auto ellipses = shapesOf<Ellipse>(view);
  ASSERT_EQ(ellipses.size(), 1u);
  EXPECT_EQ(ellipses[0]->center, Vec2(3.0, -2.0));
  EXPECT_NEAR(ellipses[0]->angle, 0.4, 1e-15);
  const BodyShape b = bodyShape(1.1, 0.4, scene.style.bodyRadius, scene.style.deformationScale);
  EXPECT_NEAR(ellipses[0]->semiMajor, b.semiMajor, 1e-15);

  const auto arrows = shapesOf<Arrow>(view);
  ASSERT_EQ(arrows.size(), 1u);
  // It starts on the body's edge, along v, so that the body hides none of it.
  const Vec2 out = arrows[0]->from - Vec2(3.0, -2.0);
  EXPECT_NEAR(std::atan2(out.y(), out.x()), std::atan2(now.v2, now.v1), 1e-12);
  const double c = std::cos(b.angle), sn = std::sin(b.angle);
  const double along = out.x() * c + out.y() * sn, across = -out.x() * sn + out.y() * c;
  EXPECT_NEAR(std::pow(along / b.semiMajor, 2) + std::pow(across / b.semiMinor, 2), 1.0, 1e-12)
      << "on the ellipse";
  EXPECT_NEAR((arrows[0]->to - arrows[0]->from).norm(), scene.style.velocityScale * now.polar.v,
              1e-12)
      << "its length is proportional to |v|";
  EXPECT_NEAR(
      std::atan2(arrows[0]->to.y() - arrows[0]->from.y(), arrows[0]->to.x() - arrows[0]->from.x()),
      std::atan2(now.v2, now.v1), 1e-12);

  // The axis n through the centre, along theta, reaching beyond the body.
  const auto lines = shapesOf<Polyline>(view);
  ASSERT_EQ(lines.size(), 1u) << "no trail yet with a single point, no grid";
  const Vec2 d = lines[0]->points[1] - lines[0]->points[0];
  EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.4, 1e-12);
  EXPECT_NEAR(0.5 * (lines[0]->points[0] + lines[0]->points[1]).x(), 3.0, 1e-12);
  EXPECT_GT(0.5 * d.norm(), b.semiMajor);
}

TEST(ParticleView, FollowCameraCentresTheParticleAtTheSceneScale) {
  Scene scene;
  Trail trail(30.0, 0.05);
  const simulation::Sample now = sampleAt(10.0, 7.0, 5.0);
  const View view = particleView(scene.input(now, trail), {0, 0, 1280, 720});
  EXPECT_EQ(view.camera.center, Vec2(7.0, 5.0));
  EXPECT_NEAR(view.camera.pixelsPerUnit, 720.0 / scene.style.view, 1e-12);
  EXPECT_EQ(view.camera.toPixels({7.0, 5.0}), Vec2(640.0, 360.0));
  // y up in the world, down in pixels; the same scale on both axes.
  const Vec2 up = view.camera.toPixels({7.0, 6.0}), right = view.camera.toPixels({8.0, 5.0});
  EXPECT_NEAR(360.0 - up.y(), right.x() - 640.0, 1e-12);
}

TEST(ParticleView, FitCameraFramesTheWholePath) {
  Scene scene;
  scene.style.camera = CameraMode::kFit;
  PathBounds bounds;
  bounds.add({-10.0, -3.0});
  bounds.add({30.0, 4.0});
  Trail trail(30.0, 0.05);
  const View view =
      particleView(scene.input(sampleAt(1.0, 0.0, 0.0), trail, bounds), {0, 0, 1280, 720});
  for (const Vec2& corner : {Vec2(-10, -3), Vec2(30, 4), Vec2(-10, 4), Vec2(30, -3)}) {
    const Vec2 p = view.camera.toPixels(corner);
    EXPECT_GT(p.x(), 0.0);
    EXPECT_LT(p.x(), 1280.0);
    EXPECT_GT(p.y(), 0.0);
    EXPECT_LT(p.y(), 720.0);
  }
}

// Over a long path the fit camera keeps the path clear of the title and
// parameter bands and of the force inset (g is on), and draws the body at
// least 40 px long; the follow camera keeps the body at its world size.
TEST(ParticleView, FitCameraKeepsThePathUncoveredAndTheBodyReadable) {
  Scene scene;
  scene.style.camera = CameraMode::kFit;
  PathBounds bounds;
  bounds.add({-100.0, -40.0});
  bounds.add({100.0, 40.0});
  Trail trail(30.0, 0.05);
  const View view =
      particleView(scene.input(sampleAt(1.0, 0.0, 0.0), trail, bounds), {0, 0, 1280, 720});
  for (const Vec2& corner : {Vec2(-100, -40), Vec2(100, 40), Vec2(-100, 40), Vec2(100, -40)}) {
    const Vec2 p = view.camera.toPixels(corner);
    EXPECT_GT(p.y(), 44.0) << "below the title band";
    EXPECT_LT(p.y(), 720.0 - 36.0) << "above the parameter band";
    EXPECT_LT(p.x(), 1280.0 - 110.0) << "left of the force inset";
  }
  const auto body = shapesOf<Ellipse>(view);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_GE(2.0 * body[0]->semiMajor * view.camera.pixelsPerUnit, 40.0 - 1e-9);
  // Its velocity arrow grows with it, starting on its edge.
  const auto arrows = shapesOf<Arrow>(view);
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_GT((arrows[0]->to - arrows[0]->from).norm() * view.camera.pixelsPerUnit, 14.0);

  scene.style.camera = CameraMode::kFollow;
  const View follow = particleView(scene.input(sampleAt(1.0, 0.0, 0.0), trail), {0, 0, 1280, 720});
  const BodyShape b = bodyShape(1.1, 0.4, scene.style.bodyRadius, scene.style.deformationScale);
  EXPECT_NEAR(shapesOf<Ellipse>(follow)[0]->semiMajor, b.semiMajor, 1e-15) << "to scale";
}

TEST(ParticleView, TrailRunsFromTheOldestKeptPointToNowAndFades) {
  Scene scene;
  scene.style.grid = false;
  scene.style.trail = 2.0;
  Trail trail(scene.style.trail, 0.1);
  for (int i = 0; i <= 50; ++i) trail.push(0.1 * i, {0.1 * i, 0.0});  // t = 0 .. 5
  const View view = particleView(scene.input(sampleAt(5.0, 5.0, 0.0), trail), {0, 0, 1280, 720});
  const auto lines = shapesOf<Polyline>(view);
  ASSERT_EQ(lines.size(), 2u);  // the trail, then the axis
  const Polyline& t = *lines[0];
  EXPECT_NEAR(t.points.front().x(), 3.0, 1e-9) << "the trail starts 2 time units back";
  EXPECT_NEAR(t.points.back().x(), 5.0, 1e-9) << "and ends at the particle";
  ASSERT_EQ(t.colors.size(), t.points.size());
  for (std::size_t i = 1; i < t.colors.size(); ++i) EXPECT_GT(t.colors[i].a, t.colors[i - 1].a);
  EXPECT_NEAR(t.colors.front().a, 0.0, 1e-6) << "fully faded at the span";
}

TEST(ParticleView, LabelsNameTheSceneTimeAndParametersWithGreekLetters) {
  Scene scene;
  Trail trail(30.0, 0.05);
  const Frame f = describeParticleFrame(scene.input(sampleAt(512.25, 0, 0), trail));
  EXPECT_EQ(f.width, 1280);
  EXPECT_EQ(f.height, 720);
  std::vector<std::string> texts;
  for (const Label& l : f.labels) texts.push_back(l.text);
  EXPECT_EQ(texts[0], "test scene");
  EXPECT_EQ(texts[1], "t = 512.25");
  EXPECT_EQ(texts[2], "\u03b3 = 3    \u03ba = 0.2    g = 1.2");
  ASSERT_EQ(f.views.size(), 3u) << "the particle view, the force inset, the labels' panels";
  const auto arrows = shapesOf<Arrow>(f.views[1]);
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_LT(arrows[0]->to.y(), arrows[0]->from.y()) << "gravity points down: (0, -g)";
  EXPECT_NEAR(arrows[0]->to.x(), arrows[0]->from.x(), 1e-12);
}

TEST(ParticleView, ElectricForceIsShownAsAnAxisAlongE) {
  Scene scene;
  scene.caption.parameters.g = 0.0;
  scene.caption.parameters.h = 0.6;
  Trail trail(30.0, 0.05);
  const Frame f = describeParticleFrame(scene.input(sampleAt(1, 0, 0), trail));
  ASSERT_EQ(f.views.size(), 3u);
  for (const Arrow* a : shapesOf<Arrow>(f.views[1])) {
    EXPECT_TRUE(a->doubleHeaded) << "Q depends on E E: no sign";
    EXPECT_NEAR(a->to.y(), a->from.y(), 1e-12) << "along E = (1, 0)";
  }
  scene.caption.parameters.h = 0.0;
  EXPECT_EQ(describeParticleFrame(scene.input(sampleAt(1, 0, 0), trail)).views.size(), 2u)
      << "no force, no inset";
}

// Every point of an arrow, its head's corners included, in pixels.
std::vector<Vec2> arrowReach(const Arrow& a, const Camera& c) {
  const Vec2 from = c.toPixels(a.from), to = c.toPixels(a.to);
  const Vec2 d = (to - from).normalized(), across(-d.y(), d.x());
  const double half = 0.5 * a.headWidthPx + 0.5 * a.widthPx;
  std::vector<Vec2> out = {from, to, to - a.headLengthPx * d + half * across,
                           to - a.headLengthPx * d - half * across};
  if (a.doubleHeaded) {
    out.push_back(from + a.headLengthPx * d + half * across);
    out.push_back(from + a.headLengthPx * d - half * across);
  }
  return out;
}

TEST(ParticleView, TheForceInsetHoldsEveryIndicatorWholeForBothForcesOfAnyStrength) {
  Trail trail(30.0, 0.05);
  for (const auto& [g, h] :
       {std::pair{2.5, 0.8}, std::pair{-40.0, 3.0}, std::pair{0.05, -0.1}, std::pair{1.0, 100.0}}) {
    Scene scene;
    scene.caption.parameters.g = g;
    scene.caption.parameters.h = h;
    const Frame f = describeParticleFrame(scene.input(sampleAt(1, 0, 0), trail));
    const View& inset = f.views[1];
    const PixelRect& r = inset.camera.viewport;
    const auto arrows = shapesOf<Arrow>(inset);
    ASSERT_EQ(arrows.size(), 1u + 3u) << "g's arrow and E's three lines";
    for (const Arrow* a : arrows) {
      for (const Vec2& p : arrowReach(*a, inset.camera)) {
        EXPECT_GE(p.x(), r.x) << g << " " << h;
        EXPECT_LE(p.x(), r.x + r.width) << g << " " << h;
        EXPECT_GE(p.y(), r.y) << g << " " << h;
        EXPECT_LE(p.y(), r.y + r.height) << g << " " << h;
      }
    }
    EXPECT_LE(r.x + r.width, 1280.0);
    EXPECT_LE(r.y + r.height, 720.0);
  }
}

TEST(ParticleView, LabelsStandOnPanelsAndLongTitlesAreShortenedNotShrunk) {
  Trail trail(30.0, 0.05);
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{400, 400}, std::pair{2560, 1440}}) {
    Scene scene;
    scene.caption.title = std::string(300, 'x');
    simulation::Sample now = sampleAt(1, 0, 0);
    ParticleViewInput in = scene.input(now, trail);
    in.frameWidth = w;
    in.frameHeight = h;
    const Frame f = describeParticleFrame(in);
    // The panels behind the title and the parameters: drawn after the trail.
    const auto boxes = shapesOf<Box>(f.views.back());
    ASSERT_EQ(boxes.size(), 2u);
    const Label& title = f.labels[0];
    EXPECT_GT(title.maxWidthPx, 0.0) << "cut short with an ellipsis";
    EXPECT_LE(title.position.x() + title.maxWidthPx, w);
    double smallest = 1e9;
    for (const Label& l : f.labels) smallest = std::min(smallest, l.sizePx);
    // 14 px at the default size; never below 0.7 of the default sizes.
    EXPECT_GE(smallest, w == 400 ? 9.79 : 14.0) << w;
  }
}

TEST(Trail, KeepsOnlyItsSpanInAFixedRing) {
  Trail trail(1.0, 0.1);
  const std::size_t capacity = trail.capacity();
  for (int i = 0; i < 1000; ++i) trail.push(0.1 * i, {static_cast<double>(i), 0.0});
  EXPECT_EQ(trail.capacity(), capacity) << "memory does not grow with the run";
  EXPECT_EQ(trail.size(), 11u);  // t = 98.9 .. 99.9
  EXPECT_EQ(trail[0].position.x(), 989.0);
  EXPECT_EQ(trail[trail.size() - 1].position.x(), 999.0);
}

TEST(Grid, NiceStepsAndLinesOverTheView) {
  EXPECT_DOUBLE_EQ(niceStep(14.0, 7.0), 2.0);
  EXPECT_DOUBLE_EQ(niceStep(0.7, 7.0), 0.1);
  EXPECT_DOUBLE_EQ(niceStep(35.0, 7.0), 5.0);
  Camera c;
  c.center = {0.5, 0.5};
  c.pixelsPerUnit = 720.0 / 14.0;
  c.viewport = {0, 0, 1280, 720};
  const std::vector<Shape> grid = worldGrid(c, 1.0);
  // The view spans x in [-11.9, 12.9] and y in [-6.5, 7.5]: lines every 2 at
  // x = -10 .. 12 and y = -6 .. 6.
  EXPECT_EQ(grid.size(), 12u + 7u);
}

TEST(TextFormat, UsesATrueMinusSign) {
  EXPECT_EQ(formatNumber(-0.5), "\u22120.5");
  EXPECT_EQ(formatFixed(3.14159, 2), "3.14");
}

}  // namespace
}  // namespace spp::frame
