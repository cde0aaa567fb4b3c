#include "pipeline/basins.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "scene/scene_loader.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;

simulation::RunSpec coexistencePoint() {
  // Fig 1(a), gamma = 0.7, g = 0.15, kappa = 0.2: two zigzags coexist.
  simulation::RunSpec run =
      scene::loadScene(std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml",
                       {{"model.gamma", "0.7"},
                        {"model.g", "0.15"},
                        {"time.transient", "1500"},
                        {"time.duration", "500"}})
          .run;
  return run;
}

TEST(InitialBox, DrawsTheSameStatesForASeedInsideTheBox) {
  const simulation::InitialBox box;
  const auto a = simulation::drawInitialStates(box, simulation::Equations::kFull, 100, 7);
  const auto b = simulation::drawInitialStates(box, simulation::Equations::kFull, 100, 7);
  const auto c = simulation::drawInitialStates(box, simulation::Equations::kFull, 100, 8);
  ASSERT_EQ(a.size(), 100u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].v, b[i].v);
    EXPECT_EQ(a[i].S, b[i].S);
    for (int k = 0; k < 2; ++k) {
      EXPECT_GE(a[i].v[k], -1.2);
      EXPECT_LT(a[i].v[k], 1.2);
      EXPECT_GE(a[i].S[k], -0.8);
      EXPECT_LT(a[i].S[k], 0.8);
    }
  }
  EXPECT_NE(a[0].v, c[0].v) << "another seed, other states";
  // The mapping is spp's own, not a library's: these digits hold on any machine.
  const auto first = simulation::drawInitialStates(box, simulation::Equations::kFull, 1, 1);
  EXPECT_DOUBLE_EQ(first[0].v[0], -0.8786960543699216);
  const auto reduced = simulation::drawInitialStates(box, simulation::Equations::kReduced, 50, 1);
  for (const auto& s : reduced) {
    EXPECT_GE(s.phi, 0.0);
    EXPECT_LT(s.phi, 6.283185307179586);
    EXPECT_GE(s.psi, 0.0);
    EXPECT_LT(s.psi, 3.141592653589793);
  }
}

TEST(Basins, SameAttractorComparesMotionPeriodAndFixedPoint) {
  analysis::Classification a;
  a.motion = Motion::kZigzag1;
  a.periodic = true;
  a.period = 10.0;
  analysis::Classification b = a;
  b.period = 10.005;
  EXPECT_TRUE(sameAttractor(a, b));
  b.period = 10.02;
  EXPECT_FALSE(sameAttractor(a, b)) << "another period";
  b = a;
  b.motion = Motion::kZigzag2;
  EXPECT_FALSE(sameAttractor(a, b));
  analysis::Classification s;
  s.motion = Motion::kStraight;
  s.phi = 0.0;
  s.psi = 1.5;
  analysis::Classification t = s;
  t.phi = 6.2831853;  // the same direction across the wrap
  EXPECT_TRUE(sameAttractor(s, t));
  t.phi = 3.14159;
  EXPECT_FALSE(sameAttractor(s, t)) << "falling the other way";
}

TEST(Basins, FindBothZigzagsWithTheirShares) {
  const simulation::RunSpec run = coexistencePoint();
  const auto starts = simulation::drawInitialStates({}, run.equations, 32, 1);
  const Basins one = findBasins(run, starts, 1, {});
  const Basins two = findBasins(run, starts, 2, {});
  ASSERT_EQ(one.attractors.size(), 2u);
  EXPECT_EQ(one.failed, 0);
  EXPECT_EQ(one.attractors[0].count + one.attractors[1].count, 32);
  std::vector<Motion> motions = {one.attractors[0].motion.motion, one.attractors[1].motion.motion};
  std::sort(motions.begin(), motions.end());
  EXPECT_EQ(motions, (std::vector<Motion>{Motion::kZigzag1, Motion::kZigzag2}));
  // Neither basin is a sliver: the zigzag-1's is about a third.
  for (const Attractor& a : one.attractors)
    EXPECT_GT(a.fraction, 0.15) << analysis::toString(a.motion.motion);
  ASSERT_EQ(two.attractors.size(), one.attractors.size());
  for (std::size_t i = 0; i < one.attractors.size(); ++i) {
    EXPECT_EQ(one.attractors[i].count, two.attractors[i].count) << "threads change nothing";
    EXPECT_EQ(one.attractors[i].initial.v, two.attractors[i].initial.v);
    EXPECT_EQ(one.attractors[i].motion.period, two.attractors[i].motion.period);
  }
  // Each state's attractor, for the figure: as many as each basin counts,
  // the representative among its own, and the same on two threads.
  ASSERT_EQ(one.attractorOf.size(), starts.size());
  EXPECT_EQ(one.attractorOf, two.attractorOf);
  for (std::size_t i = 0; i < one.attractors.size(); ++i) {
    EXPECT_EQ(std::count(one.attractorOf.begin(), one.attractorOf.end(), static_cast<int>(i)),
              one.attractors[i].count);
    const auto first =
        std::find(one.attractorOf.begin(), one.attractorOf.end(), static_cast<int>(i));
    ASSERT_NE(first, one.attractorOf.end());
    EXPECT_EQ(starts[static_cast<std::size_t>(first - one.attractorOf.begin())].v,
              one.attractors[i].initial.v);
  }
}

TEST(Basins, OneAttractorWhereTheMotionIsUnique) {
  // Fig 2(a): gamma = 2, kappa = 0.75, g = 1, above g* = 0.685: straight falling only.
  const simulation::RunSpec run =
      scene::loadScene(std::string(SPP_SOURCE_DIR) + "/scenes/gravity/straight_falling.toml").run;
  const Basins b = findBasins(run, simulation::drawInitialStates({}, run.equations, 12, 2), 0, {});
  ASSERT_EQ(b.attractors.size(), 1u);
  EXPECT_EQ(b.attractors[0].motion.motion, Motion::kStraight);
  EXPECT_DOUBLE_EQ(b.attractors[0].fraction, 1.0);
}

}  // namespace
}  // namespace spp::pipeline
