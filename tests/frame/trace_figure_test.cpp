#include "frame/trace_figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "frame/figure_axes.h"
#include "frame/palette.h"
#include "model/angles.h"
#include "support/frame_shapes.h"
#include "support/parameters.h"

namespace spp::frame {
namespace {

using test::shapesOf;

// A trace of `duration` sampled every 0.01 from a position and a velocity
// of time, with a deformation s along theta.
TraceFigure traceOf(const std::function<Vec2(double)>& position,
                    const std::function<Vec2(double)>& velocity, double duration,
                    const model::Parameters& parameters) {
  TraceFigure t;
  t.title = "a trace";
  t.caption = {
      .title = t.title, .parameters = parameters, .equations = simulation::Equations::kFull};
  for (int i = 0; i * 0.01 <= duration + 1e-9; ++i) {
    const double time = 100 + i * 0.01;
    simulation::Sample s;
    s.t = time;
    const Vec2 x = position(time), v = velocity(time);
    s.x = x.x();
    s.y = x.y();
    s.v1 = v.x();
    s.v2 = v.y();
    s.polar.v = v.norm();
    s.polar.phi = std::atan2(v.y(), v.x());
    s.polar.s = 0.8;
    s.polar.theta = s.polar.phi + 0.5 * model::kPi;  // n across v, as b < 0 makes it
    t.samples.push_back(s);
  }
  return t;
}

// Falling straight down at speed 1.4 under g = 1, far from the origin.
TraceFigure straightFall() {
  return traceOf([](double t) { return Vec2(3.0, -1.4 * t); }, [](double) { return Vec2(0, -1.4); },
                 10.0, test::params(2, 0.75, 1.0));
}

// Circles of radius 3 at angular speed 0.57 whose centre drifts along x at
// 0.2: three turns under g = 0.7.
TraceFigure circularDrift() {
  const double r = 3, w = 0.57, drift = 0.2;
  return traceOf(
      [=](double t) { return Vec2(r * std::cos(w * t) + drift * t, r * std::sin(w * t)); },
      [=](double t) { return Vec2(-r * w * std::sin(w * t) + drift, r * w * std::cos(w * t)); },
      33.0, test::params(3, 0.2, 0.7));
}

Frame describe(const TraceFigure& t, int width = 1100, int height = 700) {
  Frame f;
  f.width = width;
  f.height = height;
  describeTraceFigure(t, {0, 0, static_cast<double>(width), static_cast<double>(height)},
                      Typesetting{2.0}, f);
  return f;
}

bool inside(const PixelRect& r, const Vec2& p) {
  return p.x() >= r.x && p.x() <= r.x + r.width && p.y() >= r.y && p.y() <= r.y + r.height;
}

// The direction arrows: those of the plot's view (the forces are in another).
std::vector<const Arrow*> directionArrows(const Frame& f) { return shapesOf<Arrow>(f.views[0]); }

std::size_t labelsWithText(const Frame& f, const std::string& text) {
  return static_cast<std::size_t>(std::count_if(f.labels.begin(), f.labels.end(),
                                                [&](const Label& l) { return l.text == text; }));
}

TEST(TraceFigure, OneUnitOfLengthIsTheSameOnBothAxes) {
  for (const TraceFigure& t : {straightFall(), circularDrift()}) {
    for (const auto& [w, h] : {std::pair{1100, 700}, std::pair{600, 1000}}) {
      const Frame f = describe(t, w, h);
      ASSERT_GE(f.views.size(), 2u);
      const Camera& c = f.views[0].camera;
      const Vec2 o = c.toPixels({0, 0}), ex = c.toPixels({1, 0}), ey = c.toPixels({0, 1});
      EXPECT_NEAR((ex - o).norm(), (ey - o).norm(), 1e-9) << "pixels per unit in x and y";
      EXPECT_GT((ey - o).norm(), 0.0);
    }
  }
}

TEST(TraceFigure, TheWholePathAndEverySnapshotAreInsideThePlot) {
  for (const TraceFigure& t : {straightFall(), circularDrift()}) {
    for (const auto& [w, h] : {std::pair{1100, 700}, std::pair{500, 900}, std::pair{1600, 400}}) {
      const Frame f = describe(t, w, h);
      const Camera& c = f.views[0].camera;
      const PixelRect plot = c.viewport;
      for (const simulation::Sample& s : t.samples) {
        ASSERT_TRUE(inside(plot, c.toPixels({s.x, s.y}))) << s.t;
      }
      for (const Ellipse* e : shapesOf<Ellipse>(f.views[0])) {
        for (double a = 0; a < model::kTwoPi; a += 0.1) {
          const Vec2 local(e->semiMajor * std::cos(a), e->semiMinor * std::sin(a));
          const Vec2 p =
              e->center + Vec2(local.x() * std::cos(e->angle) - local.y() * std::sin(e->angle),
                               local.x() * std::sin(e->angle) + local.y() * std::cos(e->angle));
          EXPECT_TRUE(inside(plot, c.toPixels(p))) << w << "x" << h;
        }
      }
      // The long axes and the arrows too.
      for (const Polyline* l : shapesOf<Polyline>(f.views[0])) {
        if (l->points.size() != 2) continue;
        for (const Vec2& p : l->points) EXPECT_TRUE(inside(plot, c.toPixels(p)));
      }
      for (const Arrow* a : directionArrows(f)) {
        EXPECT_TRUE(inside(plot, c.toPixels(a->from)));
        EXPECT_TRUE(inside(plot, c.toPixels(a->to)));
      }
    }
  }
}

TEST(TraceFigure, SnapshotsAndArrowsAsTheChoicesSay) {
  for (const TraceFigure& t : {straightFall(), circularDrift()}) {
    const TraceChoices c = traceChoices(t);
    const Frame f = describe(t);
    EXPECT_GE(c.snapshots, 3) << "several snapshots even of a straight motion";
    EXPECT_LE(c.snapshots, 14);
    EXPECT_GE(c.arrows, c.snapshots - 1);
    EXPECT_EQ(shapesOf<Ellipse>(f.views[0]).size(), static_cast<std::size_t>(c.snapshots));
    EXPECT_EQ(directionArrows(f).size(), static_cast<std::size_t>(c.arrows));
    // Each snapshot with its long axis n through it, along theta.
    const auto ellipses = shapesOf<Ellipse>(f.views[0]);
    std::size_t axes = 0;
    for (const Polyline* l : shapesOf<Polyline>(f.views[0])) {
      if (l->points.size() != 2) continue;
      const Vec2 middle = 0.5 * (l->points[0] + l->points[1]);
      for (const Ellipse* e : ellipses) {
        if ((middle - e->center).norm() > 1e-9) continue;
        const Vec2 d = (l->points[1] - l->points[0]).normalized();
        EXPECT_NEAR(std::abs(d.dot(Vec2(std::cos(e->angle), std::sin(e->angle)))), 1.0, 1e-9);
        EXPECT_GT((l->points[1] - l->points[0]).norm(), 2 * e->semiMajor);
        ++axes;
      }
    }
    EXPECT_EQ(axes, ellipses.size());
  }
  // At even time steps, the first and last sample among them.
  const TraceFigure t = circularDrift();
  const Frame described = describe(t);  // the shapes point into it
  const auto ellipses = shapesOf<Ellipse>(described.views[0]);
  EXPECT_NEAR(ellipses.front()->center.x(), t.samples.front().x, 1e-12);
  EXPECT_NEAR(ellipses.back()->center.y(), t.samples.back().y, 1e-12);
}

TEST(TraceFigure, SnapshotsHaveTheAnimationsShapeRule) {
  const TraceFigure t = straightFall();
  const TraceChoices c = traceChoices(t);
  const Frame described = describe(t);  // the shapes point into it
  for (const Ellipse* e : shapesOf<Ellipse>(described.views[0])) {
    EXPECT_NEAR(e->semiMajor * e->semiMinor, c.bodyRadius * c.bodyRadius, 1e-12) << "constant area";
    EXPECT_NEAR(e->semiMajor / e->semiMinor, std::exp(t.deformationScale * 0.8), 1e-12)
        << "aspect exp(k s)";
    EXPECT_NEAR(std::cos(e->angle), 1.0, 1e-12) << "long axis n across the fall";
  }
  // Neighbouring snapshots along the straight path do not touch.
  const auto ellipses = shapesOf<Ellipse>(described.views[0]);
  for (std::size_t i = 1; i < ellipses.size(); ++i) {
    EXPECT_GT((ellipses[i]->center - ellipses[i - 1]->center).norm(), 2 * ellipses[i]->semiMajor);
  }
}

// The sample at arc length `at` along the path (the last one before it).
const simulation::Sample& atArcLength(const TraceFigure& t, double at) {
  double along = 0;
  for (std::size_t i = 1; i < t.samples.size(); ++i) {
    along += (Vec2(t.samples[i].x, t.samples[i].y) - Vec2(t.samples[i - 1].x, t.samples[i - 1].y))
                 .norm();
    if (along >= at) return t.samples[i - 1];
  }
  return t.samples.back();
}

TEST(TraceFigure, ArrowsAreTangentAndPointTheWayTheParticleGoes) {
  for (const TraceFigure& t : {straightFall(), circularDrift()}) {
    const TraceChoices c = traceChoices(t);
    const Frame described = describe(t);  // the shapes point into it
    const auto arrows = directionArrows(described);
    for (std::size_t j = 0; j < arrows.size(); ++j) {
      const Arrow* a = arrows[j];
      const Vec2 d = (a->to - a->from).normalized();
      const simulation::Sample& s =
          atArcLength(t, (static_cast<double>(j) + 0.5) * c.pathLength / c.arrows);
      EXPECT_LT((0.5 * (a->from + a->to) - Vec2(s.x, s.y)).norm(), 0.02) << "on the path";
      const Vec2 v = Vec2(s.v1, s.v2).normalized();
      EXPECT_GT(d.dot(v), 0.0) << "forwards";
      EXPECT_GT(d.dot(v), 0.99) << "tangent";
    }
  }
}

TEST(TraceFigure, ArrowsAtEvenArcLengthIntervals) {
  const TraceFigure t = circularDrift();
  const TraceChoices c = traceChoices(t);
  const Frame described = describe(t);  // the shapes point into it
  const auto arrows = directionArrows(described);
  ASSERT_GE(arrows.size(), 2u);
  // Between neighbours along the path: the path's length over their count
  // (a chord of a circle of radius >= 2.8 a little shorter than the arc).
  const double spacing = c.pathLength / c.arrows;
  for (std::size_t i = 1; i < arrows.size(); ++i) {
    const double chord =
        (0.5 * (arrows[i]->from + arrows[i]->to) - 0.5 * (arrows[i - 1]->from + arrows[i - 1]->to))
            .norm();
    EXPECT_LE(chord, spacing * 1.001);
    EXPECT_GT(chord, spacing * 0.9);
  }
}

TEST(TraceFigure, AStraightMotionAndACircularDriftComeOutDifferently) {
  auto directions = [](const TraceFigure& t) {
    std::vector<double> out;
    const Frame described = describe(t);  // the shapes point into it
    for (const Arrow* a : directionArrows(described)) {
      out.push_back(std::atan2(a->to.y() - a->from.y(), a->to.x() - a->from.x()));
    }
    return out;
  };
  const std::vector<double> straight = directions(straightFall());
  for (const double a : straight) EXPECT_NEAR(a, straight.front(), 1e-9) << "all one way";
  // The circular drift's arrows turn through every direction, three times.
  const std::vector<double> circling = directions(circularDrift());
  double turned = 0;
  for (std::size_t i = 1; i < circling.size(); ++i)
    turned += std::remainder(circling[i] - circling[i - 1], model::kTwoPi);
  EXPECT_GT(std::abs(turned), 2.5 * model::kTwoPi);
}

TEST(TraceFigure, TheForceIsDrawnOnceWithItsStrength) {
  {
    const Frame f = describe(circularDrift());
    ASSERT_EQ(f.views.size(), 2u);
    std::size_t force = 0;
    for (const Arrow* a : shapesOf<Arrow>(f.views[1])) {
      EXPECT_FALSE(a->doubleHeaded);
      EXPECT_LT(a->to.y(), a->from.y()) << "(0, -g): down";
      EXPECT_NEAR(a->to.x(), a->from.x(), 1e-9);
      ++force;
    }
    EXPECT_EQ(force, 1u);
    EXPECT_EQ(labelsWithText(f, "g = 0.7"), 1u);
  }
  {
    // The electric-like field: an axis, double-headed lines along E = (1, 0).
    TraceFigure t = circularDrift();
    t.caption.parameters = test::params(3, 0.5, 0.0, 0.6);
    const Frame f = describe(t);
    const auto lines = shapesOf<Arrow>(f.views[1]);
    ASSERT_EQ(lines.size(), 3u);
    for (const Arrow* a : lines) {
      EXPECT_TRUE(a->doubleHeaded);
      EXPECT_NEAR(a->to.y(), a->from.y(), 1e-9) << "along E = (1, 0)";
    }
    EXPECT_EQ(labelsWithText(f, "h = 0.6"), 1u);
    EXPECT_EQ(labelsWithText(f, "g = 0"), 0u);
  }
  {
    // No force: nothing drawn for one.
    TraceFigure t = circularDrift();
    t.caption.parameters = test::params(3, 0.5);
    EXPECT_TRUE(shapesOf<Arrow>(describe(t).views[1]).empty());
  }
}

// A label's box, near enough: its estimated width, from an ascender's
// height above the baseline to a descender's below.
PixelRect boxOf(const Label& l) {
  const double w = estimatedTextWidth(l.text, l.sizePx), x = l.position.x();
  const double left = l.anchor == Anchor::kLeft    ? x
                      : l.anchor == Anchor::kRight ? x - w
                                                   : x - w / 2;
  return {left, l.position.y() - 0.8 * l.sizePx, w, 1.05 * l.sizePx};
}

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

TEST(TraceFigure, AxisLabelsTitleAndParametersWithNoTextTouchingOtherTextOrTheEdge) {
  for (const TraceFigure& t : {straightFall(), circularDrift()}) {
    const TraceFigure* trace = &t;
    const auto [w, h] = traceFigureSize(*trace, std::nullopt, std::nullopt, Typesetting{2.0});
    const Frame f = describe(t, w, h);
    EXPECT_EQ(labelsWithText(f, "x"), 1u);
    EXPECT_EQ(labelsWithText(f, "y"), 1u);
    EXPECT_EQ(labelsWithText(f, "a trace"), 1u);
    const std::string parameters = parameterLine(t.caption);
    EXPECT_EQ(std::count_if(f.labels.begin(), f.labels.end(),
                            [&](const Label& l) { return l.text.starts_with(parameters); }),
              1);
    const PixelRect figure{0, 0, static_cast<double>(w), static_cast<double>(h)};
    for (std::size_t i = 0; i < f.labels.size(); ++i) {
      const PixelRect a = boxOf(f.labels[i]);
      EXPECT_GE(a.x, 2.0) << f.labels[i].text;
      EXPECT_GE(a.y, 2.0) << f.labels[i].text;
      EXPECT_LE(a.x + a.width, figure.width - 2.0) << f.labels[i].text;
      EXPECT_LE(a.y + a.height, figure.height - 2.0) << f.labels[i].text;
      for (std::size_t k = i + 1; k < f.labels.size(); ++k) {
        EXPECT_FALSE(overlap(a, boxOf(f.labels[k])))
            << f.labels[i].text << " and " << f.labels[k].text;
      }
    }
  }
}

TEST(TraceFigure, AParticleAtRestIsOneSnapshotInAPlotAUnitAcross) {
  // A motionless state, still creeping by 1e-12.
  const TraceFigure t =
      traceOf([](double s) { return Vec2(0.58 + 1e-14 * s, 0.17); },
              [](double) { return Vec2(1e-14, 0); }, 50.0, test::params(-0.5, 0.5));
  const TraceChoices c = traceChoices(t);
  EXPECT_EQ(c.snapshots, 1);
  EXPECT_EQ(c.arrows, 0);
  const Frame f = describe(t);
  EXPECT_EQ(shapesOf<Ellipse>(f.views[0]).size(), 1u);
  EXPECT_TRUE(directionArrows(f).empty());
  const auto [lo, hi] = f.views[0].camera.visibleWorld();
  EXPECT_GT((hi - lo).minCoeff(), 1.0);
  EXPECT_LT((hi - lo).minCoeff(), 3.0);
}

TEST(TraceFigure, TheSizeFollowsThePathWhereNotGiven) {
  const TraceFigure fall = straightFall(), drift = circularDrift();
  const auto [fw, fh] = traceFigureSize(fall, std::nullopt, std::nullopt, Typesetting{2.0});
  EXPECT_GT(fh, fw) << "a fall: taller than wide";
  const auto [dw, dh] = traceFigureSize(drift, std::nullopt, std::nullopt, Typesetting{2.0});
  EXPECT_GT(dw, dh) << "a drift along x: wider than tall";
  EXPECT_EQ(traceFigureSize(drift, 800, 600, Typesetting{2.0}), std::make_pair(800, 600));
  EXPECT_EQ(traceFigureSize(drift, 900, std::nullopt, Typesetting{2.0}).first, 900);
  EXPECT_EQ(traceFigureSize(drift, std::nullopt, 500, Typesetting{2.0}).second, 500);
  // Twice the scale: twice the size.
  const auto [w2, h2] = traceFigureSize(drift, std::nullopt, std::nullopt, Typesetting{4.0});
  EXPECT_NEAR(w2, 2 * dw, 2);
  EXPECT_NEAR(h2, 2 * dh, 2);
}

}  // namespace
}  // namespace spp::frame
