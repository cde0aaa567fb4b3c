#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "integrate/sample_clock.h"
#include "model/angles.h"
#include "simulation/run.h"
#include "simulation/run_spec.h"

// simulation::run taken up at a checkpoint it recorded gives the samples of
// the run from t = 0, every field bit for bit, whatever the equations and
// integrator: what a rank of a shared render starts from.
namespace spp::simulation {
namespace {

using integrate::SampleClock;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameBits(const Sample& a, const Sample& b) {
  return sameBits(a.t, b.t) && sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.v1, b.v1) &&
         sameBits(a.v2, b.v2) && sameBits(a.s11, b.s11) && sameBits(a.s12, b.s12) &&
         sameBits(a.polar.v, b.polar.v) && sameBits(a.polar.phi, b.polar.phi) &&
         sameBits(a.polar.s, b.polar.s) && sameBits(a.polar.theta, b.polar.theta) &&
         sameBits(a.polar.psi, b.polar.psi);
}

std::vector<Sample> samplesOf(const RunSpec& spec, const SampleClock& clock,
                              const Checkpoint* from = nullptr,
                              const CheckpointRequest* record = nullptr) {
  std::vector<Sample> out;
  RunCallbacks callbacks;
  callbacks.onSample = [&](const Sample& s) { out.push_back(s); };
  if (from) {
    run(spec, clock, callbacks, *from);
  } else if (record) {
    run(spec, clock, callbacks, *record);
  } else {
    run(spec, clock, callbacks);
  }
  return out;
}

RunSpec zigzag(Equations equations, Method method) {
  RunSpec spec;
  spec.equations = equations;
  spec.parameters.gamma = 3.0;
  spec.parameters.kappa = 0.2;
  spec.parameters.g = 0.9;
  spec.integrator.method = method;
  spec.integrator.dt = method == Method::kRk4 ? 1e-3 : 1e-4;
  spec.integrator.rtol = 1e-8;
  spec.integrator.atol = 1e-11;
  spec.time.transient = 20.0;
  spec.time.duration = 10.0;
  return spec;
}

struct Case {
  const char* name;
  Equations equations;
  Method method;
};

TEST(RunCheckpoint, TakenUpAtEachCheckpointTheSamplesAreTheSameBits) {
  const Case cases[] = {
      {"full, dopri5", Equations::kFull, Method::kDopri5},
      {"full, rk4", Equations::kFull, Method::kRk4},
      {"reduced, dopri5", Equations::kReduced, Method::kDopri5},
      {"reduced-s, dopri5", Equations::kReducedS, Method::kDopri5},
      {"reduced-s, rk4", Equations::kReducedS, Method::kRk4},
  };
  for (const Case& c : cases) {
    const RunSpec spec = zigzag(c.equations, c.method);
    // From inside the transient, as a render's trail lead-in is sampled.
    const SampleClock clock(17.0, 0.04, endTime(spec));
    const std::vector<Sample> whole = samplesOf(spec, clock);
    ASSERT_EQ(static_cast<std::int64_t>(whole.size()), clock.count()) << c.name;
    CheckpointRequest request;
    request.beforeSamples = {0, 1, 30, 31, 200, clock.count() - 1};
    std::vector<Checkpoint> taken;
    request.onCheckpoint = [&](std::size_t i, const Checkpoint& cp) {
      EXPECT_EQ(i, taken.size());
      taken.push_back(cp);
      return true;
    };
    const std::vector<Sample> recorded = samplesOf(spec, clock, nullptr, &request);
    ASSERT_EQ(recorded.size(), whole.size()) << c.name;
    for (std::size_t j = 0; j < whole.size(); ++j)
      ASSERT_TRUE(sameBits(recorded[j], whole[j])) << c.name << ": recording changed sample " << j;
    ASSERT_EQ(taken.size(), request.beforeSamples.size()) << c.name;
    for (std::size_t i = 0; i < taken.size(); ++i) {
      const Checkpoint& from = taken[i];
      EXPECT_LE(from.sample, request.beforeSamples[i]) << c.name;
      const std::vector<Sample> resumed = samplesOf(spec, clock, &from);
      ASSERT_EQ(resumed.size() + static_cast<std::size_t>(from.sample), whole.size()) << c.name;
      for (std::size_t j = 0; j < resumed.size(); ++j) {
        const std::size_t k = j + static_cast<std::size_t>(from.sample);
        ASSERT_TRUE(sameBits(resumed[j], whole[k]))
            << c.name << ", checkpoint " << i << " at t = " << from.t << ": sample " << k;
      }
    }
  }
}

TEST(RunCheckpoint, ACheckpointRemembersTheLastVelocityAndDeformationSeen) {
  const RunSpec spec = zigzag(Equations::kFull, Method::kDopri5);
  const SampleClock clock(0.0, 0.1, endTime(spec));
  const std::vector<Sample> whole = samplesOf(spec, clock);
  CheckpointRequest request;
  request.beforeSamples = {0, 57};
  std::vector<Checkpoint> taken;
  request.onCheckpoint = [&](std::size_t, const Checkpoint& cp) {
    taken.push_back(cp);
    return true;
  };
  samplesOf(spec, clock, nullptr, &request);
  ASSERT_EQ(taken.size(), 2u);
  // None before the first sample; then the sample before the checkpoint's.
  EXPECT_EQ(taken[0].lastV[0], 0.0);
  EXPECT_EQ(taken[0].lastS[1], 0.0);
  const Sample& before = whole[static_cast<std::size_t>(taken[1].sample - 1)];
  EXPECT_EQ(taken[1].lastV[0], before.v1);
  EXPECT_EQ(taken[1].lastV[1], before.v2);
  EXPECT_EQ(taken[1].lastS[0], before.s11);
  EXPECT_EQ(taken[1].lastS[1], before.s12);
}

TEST(RunCheckpoint, WhereVAndSAreZeroTheSamplesKeepTheAnglesTheCheckpointSaw) {
  // At rest with no force the particle stays at rest: v = s = 0 in every
  // sample, whose angles are the last ones seen, the checkpoint's here.
  RunSpec spec;
  spec.parameters.gamma = -1.0;
  spec.initial.v = {0.0, 0.0};
  spec.initial.S = {0.0, 0.0};
  spec.time.transient = 1.0;
  spec.time.duration = 2.0;
  const SampleClock clock(0.0, 0.5, endTime(spec));
  CheckpointRequest request;
  request.beforeSamples = {3};
  std::vector<Checkpoint> taken;
  request.onCheckpoint = [&](std::size_t, const Checkpoint& cp) {
    taken.push_back(cp);
    return false;
  };
  samplesOf(spec, clock, nullptr, &request);
  ASSERT_EQ(taken.size(), 1u);
  Checkpoint from = taken[0];
  from.lastV = {0.0, 2.0};
  from.lastS = {0.0, 0.5};
  const std::vector<Sample> resumed = samplesOf(spec, clock, &from);
  ASSERT_FALSE(resumed.empty());
  for (const Sample& s : resumed) {
    EXPECT_EQ(s.polar.v, 0.0);
    EXPECT_DOUBLE_EQ(s.polar.phi, 0.5 * model::kPi);
    EXPECT_DOUBLE_EQ(s.polar.theta, 0.25 * model::kPi);
  }
}

TEST(RunCheckpoint, ACheckpointOfOtherEquationsIsRefused) {
  const RunSpec full = zigzag(Equations::kFull, Method::kDopri5);
  const SampleClock clock(0.0, 0.1, endTime(full));
  CheckpointRequest request;
  request.beforeSamples = {10};
  Checkpoint taken;
  request.onCheckpoint = [&](std::size_t, const Checkpoint& cp) {
    taken = cp;
    return false;
  };
  samplesOf(full, clock, nullptr, &request);
  EXPECT_THROW(samplesOf(zigzag(Equations::kReduced, Method::kDopri5), clock, &taken),
               std::invalid_argument);
}

}  // namespace
}  // namespace spp::simulation
