#include "integrate/checkpoint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "integrate/dopri5.h"
#include "integrate/rk4.h"
#include "model/full_model.h"
#include "support/zigzag_gravity.h"

// A run taken up at a checkpoint gives the uninterrupted run's samples bit
// for bit: what lets the ranks of a shared render each start at their own
// frames (src/distributed/render.cpp) and still draw one process's bytes.
namespace spp::integrate {
namespace {

using model::FullModel;
using State = FullModel::State;

using test::zigzagGravity;

struct AllSamples {
  std::vector<double> t;
  std::vector<State> y;
  void sample(double time, const State& s) {
    t.push_back(time);
    y.push_back(s);
  }
  void stepped(double) {}
};

bool sameBits(const State& a, const State& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * State::RowsAtCompileTime) == 0;
}

// Every sample of `resumed` is the uninterrupted run's sample of the same
// index, to the bit; the count of them says where the resumed run began.
void expectSuffix(const AllSamples& whole, const AllSamples& resumed, std::int64_t first,
                  const char* what) {
  ASSERT_EQ(resumed.t.size() + static_cast<std::size_t>(first), whole.t.size()) << what;
  for (std::size_t i = 0; i < resumed.t.size(); ++i) {
    const std::size_t j = i + static_cast<std::size_t>(first);
    ASSERT_EQ(std::memcmp(&resumed.t[i], &whole.t[j], sizeof(double)), 0)
        << what << ", sample " << j;
    ASSERT_TRUE(sameBits(resumed.y[i], whole.y[j]))
        << what << ", sample " << j << " at t = " << whole.t[j] << ": " << resumed.y[i].transpose()
        << " against " << whole.y[j].transpose();
  }
}

// Asks for a checkpoint before every `stride`-th sample, and keeps them.
struct Taken {
  std::vector<std::int64_t> asked;
  std::vector<Checkpoint<State>> checkpoints;
  CheckpointRecorder<State> recorder() {
    return CheckpointRecorder<State>(asked, [this](std::size_t i, const Checkpoint<State>& c) {
      EXPECT_EQ(i, checkpoints.size());
      checkpoints.push_back(c);
      return true;
    });
  }
};

Taken everyNth(std::int64_t count, std::int64_t stride) {
  Taken taken;
  for (std::int64_t k = 0; k < count; k += stride) taken.asked.push_back(k);
  taken.asked.push_back(count - 1);
  return taken;
}

// Before each sample asked for, and never later than it.
void expectWellPlaced(const Taken& taken, const SampleClock& clock, double t0) {
  ASSERT_EQ(taken.checkpoints.size(), taken.asked.size());
  for (std::size_t i = 0; i < taken.asked.size(); ++i) {
    const Checkpoint<State>& c = taken.checkpoints[i];
    EXPECT_LE(c.sample, taken.asked[i]);
    if (c.t > t0) {
      EXPECT_LT(c.t, clock.time(taken.asked[i]));
      EXPECT_GT(clock.time(c.sample), c.t) << "a sample left behind";
    } else {
      EXPECT_EQ(c.sample, 0) << "the run's start";
    }
  }
}

struct Dopri5Case {
  const char* name;
  Dopri5Settings settings;
  double first, every, last;
};

TEST(Checkpoint, Dopri5TakenUpAtAnyCheckpointGivesTheSameBits) {
  const FullModel m(zigzagGravity());
  const Dopri5Case cases[] = {
      // Several samples a step, and a first step so large that it is rejected.
      {"dense samples", {1e-9, 1e-12, 1.0}, 0.0, 1.0 / 64, 12.0},
      // Several steps a sample; loose tolerances reject steps along the way.
      {"sparse samples", {1e-4, 1e-7, 1e-4}, 3.0, 0.37, 40.0},
      // The sample times start inside the run, as a render's lead-in does.
      {"samples from t = 5", {1e-7, 1e-10, 1e-4}, 5.0, 0.05, 20.0},
  };
  for (const Dopri5Case& c : cases) {
    const SampleClock clock(c.first, c.every, c.last);
    AllSamples whole, recorded;
    const StepStatistics stats =
        integrateDopri5(m, test::zigzagGravityStart(), 0.0, c.settings, clock, whole);
    EXPECT_GT(stats.rejected, 0) << c.name << ": the run should reject steps";
    Taken taken = everyNth(clock.count(), 7);
    CheckpointRecorder<State> recorder = taken.recorder();
    integrateDopri5(m, test::zigzagGravityStart(), 0.0, c.settings, clock, recorded, &recorder);
    expectSuffix(whole, recorded, 0, "recording changed the run");
    expectWellPlaced(taken, clock, 0.0);
    for (const Checkpoint<State>& from : taken.checkpoints) {
      AllSamples resumed;
      integrateDopri5From(m, from, c.settings, clock, resumed);
      expectSuffix(whole, resumed, from.sample, c.name);
    }
  }
}

TEST(Checkpoint, Dopri5NeedsTheStepSizeItCarried) {
  // Taken up from (t, y) alone, with the first step of the settings, the
  // steps differ: the test above would catch a rank that started so.
  const FullModel m(zigzagGravity());
  const Dopri5Settings settings{1e-9, 1e-12, 1e-4};
  const SampleClock clock(0.0, 0.05, 10.0);
  AllSamples whole;
  integrateDopri5(m, test::zigzagGravityStart(), 0.0, settings, clock, whole);
  Taken taken;
  taken.asked = {100};
  CheckpointRecorder<State> recorder = taken.recorder();
  AllSamples ignored;
  integrateDopri5(m, test::zigzagGravityStart(), 0.0, settings, clock, ignored, &recorder);
  ASSERT_EQ(taken.checkpoints.size(), 1u);
  Checkpoint<State> wrong = taken.checkpoints[0];
  ASSERT_NE(wrong.h, settings.firstStep);
  wrong.h = settings.firstStep;
  AllSamples resumed;
  integrateDopri5From(m, wrong, settings, clock, resumed);
  ASSERT_EQ(resumed.t.size() + static_cast<std::size_t>(wrong.sample), whole.t.size());
  bool differs = false;
  for (std::size_t i = 0; i < resumed.t.size(); ++i)
    differs =
        differs || !sameBits(resumed.y[i], whole.y[i + static_cast<std::size_t>(wrong.sample)]);
  EXPECT_TRUE(differs);
}

TEST(Checkpoint, Rk4TakenUpAtAnyCheckpointGivesTheSameBits) {
  const FullModel m(zigzagGravity());
  // 0.0137 is no multiple of dt: the samples come from the steps' interpolants.
  for (const double every : {0.0137, 0.0003, 0.5}) {
    const SampleClock clock(1.0, every, 4.0);
    AllSamples whole, recorded;
    integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, clock, whole);
    Taken taken = everyNth(clock.count(), std::max<std::int64_t>(5, clock.count() / 150));
    CheckpointRecorder<State> recorder = taken.recorder();
    integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, clock, recorded, &recorder);
    expectSuffix(whole, recorded, 0, "recording changed the run");
    expectWellPlaced(taken, clock, 0.0);
    for (const Checkpoint<State>& from : taken.checkpoints) {
      AllSamples resumed;
      integrateRk4From(m, from, 0.0, 1e-3, clock, resumed);
      expectSuffix(whole, resumed, from.sample, "rk4");
    }
    // A step index one off puts the steps off the run's grid.
    Checkpoint<State> wrong = taken.checkpoints[taken.checkpoints.size() / 2];
    ++wrong.step;
    AllSamples off;
    integrateRk4From(m, wrong, 0.0, 1e-3, clock, off);
    bool differs = false;
    for (std::size_t i = 0; i < off.t.size(); ++i)
      differs = differs || !sameBits(off.y[i], whole.y[i + static_cast<std::size_t>(wrong.sample)]);
    EXPECT_TRUE(differs) << "every = " << every;
  }
}

TEST(Checkpoint, SamplesAtTheStartAreTakenUpFromTheStart) {
  // Samples at t0 come before any step: their checkpoint is the run's start.
  const FullModel m(zigzagGravity());
  const SampleClock clock(0.0, 0.25, 3.0);
  for (const bool rk4 : {false, true}) {
    AllSamples whole, ignored;
    Taken taken;
    taken.asked = {0, 0, 1};
    CheckpointRecorder<State> recorder = taken.recorder();
    if (rk4) {
      integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, clock, whole);
      integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, clock, ignored, &recorder);
    } else {
      integrateDopri5(m, test::zigzagGravityStart(), 0.0, Dopri5Settings{}, clock, whole);
      integrateDopri5(m, test::zigzagGravityStart(), 0.0, Dopri5Settings{}, clock, ignored,
                      &recorder);
    }
    ASSERT_EQ(taken.checkpoints.size(), 3u);
    for (const Checkpoint<State>& from : taken.checkpoints) {
      if (&from != &taken.checkpoints.back()) {
        EXPECT_EQ(from.sample, 0);
        EXPECT_EQ(from.t, 0.0);
      } else {
        EXPECT_GT(from.t, 0.0) << "sample 1 comes from a step";
      }
      AllSamples resumed;
      if (rk4) {
        integrateRk4From(m, from, 0.0, 1e-3, clock, resumed);
      } else {
        integrateDopri5From(m, from, Dopri5Settings{}, clock, resumed);
      }
      expectSuffix(whole, resumed, from.sample,
                   rk4 ? "rk4 near the start" : "dopri5 near the start");
    }
  }
}

TEST(Checkpoint, ARecorderThatSaysStopEndsTheRunThere) {
  const FullModel m(zigzagGravity());
  const SampleClock clock(0.0, 0.1, 50.0);
  for (const bool rk4 : {false, true}) {
    AllSamples samples;
    std::vector<Checkpoint<State>> kept;
    CheckpointRecorder<State> recorder({20, 40}, [&](std::size_t i, const Checkpoint<State>& c) {
      kept.push_back(c);
      return i == 0;
    });
    if (rk4) {
      integrateRk4(m, test::zigzagGravityStart(), 0.0, 1e-3, clock, samples, &recorder);
    } else {
      integrateDopri5(m, test::zigzagGravityStart(), 0.0, Dopri5Settings{}, clock, samples,
                      &recorder);
    }
    ASSERT_EQ(kept.size(), 2u);
    // Stopped before the samples from the second checkpoint on.
    EXPECT_EQ(static_cast<std::int64_t>(samples.t.size()), kept[1].sample);
  }
}

}  // namespace
}  // namespace spp::integrate
