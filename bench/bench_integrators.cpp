// Speed of the integrators against a plain scalar loop doing the same
// arithmetic. Target (issue 2): spp's RK4 no slower than 1.3 x the plain loop.
//   build/spp_bench                       all of them
//   build/spp_bench --benchmark_filter=Step
#include <benchmark/benchmark.h>

#include <cstdio>

#include "integrate/dopri5.h"
#include "integrate/rk4.h"
#include "model/full_model.h"
#include "output/csv_writer.h"
#include "plain_rk4.h"
#include "scene/scene_loader.h"
#include "simulation/run.h"

namespace {

using spp::model::FullModel;

spp::model::Parameters zigzag() {
  spp::model::Parameters p;
  p.gamma = 3.0;
  p.kappa = 0.2;
  p.g = 1.2;
  return p;
}

FullModel::State start() {
  FullModel::State y;
  y << 0.0, 0.0, 0.5, 0.1, 0.1, 0.0;
  return y;
}

struct NullSink {
  double last = 0.0;
  void sample(double, const FullModel::State& y) { last += y[FullModel::kV1]; }
  void stepped(double) {}
};

constexpr double kDt = 1e-4;

void BM_Rk4Step(benchmark::State& state) {
  const FullModel m(zigzag());
  FullModel::State y = start(), f0, y1;
  for (auto _ : state) {
    m.derivative(y, f0);
    spp::integrate::rk4Step(m, y, f0, kDt, y1);
    y = y1;
    benchmark::DoNotOptimize(y);
  }
  state.SetLabel("one step: 4 evaluations of the full model");
}
BENCHMARK(BM_Rk4Step);

void BM_PlainLoopStep(benchmark::State& state) {
  const PlainParams p{3.0, 0.2, -1.0, -0.5, 1.2, 0.0};
  PlainState s{0.0, 0.0, 0.5, 0.1, 0.1, 0.0};
  for (auto _ : state) {
    s = plainRk4(s, p, kDt, 1);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel("the plain scalar loop, one step");
}
BENCHMARK(BM_PlainLoopStep);

// 10^7 steps: t = 0 .. 1000 at dt = 1e-4, sampled every 0.01 (10^5 samples).
void BM_Rk4Run1e7(benchmark::State& state) {
  const FullModel m(zigzag());
  for (auto _ : state) {
    NullSink sink;
    spp::integrate::integrateRk4(m, start(), 0.0, kDt,
                                 spp::integrate::SampleClock(0.0, 0.01, 1000.0), sink);
    benchmark::DoNotOptimize(sink.last);
  }
  state.counters["ns/step"] = benchmark::Counter(
      1e7, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rk4Run1e7)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PlainLoopRun1e7(benchmark::State& state) {
  const PlainParams p{3.0, 0.2, -1.0, -0.5, 1.2, 0.0};
  for (auto _ : state) {
    PlainState s = plainRk4({0.0, 0.0, 0.5, 0.1, 0.1, 0.0}, p, kDt, 10000000);
    benchmark::DoNotOptimize(s);
  }
  state.counters["ns/step"] = benchmark::Counter(
      1e7, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlainLoopRun1e7)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same 1000 time units with the adaptive method at its default tolerance.
void BM_Dopri5Run(benchmark::State& state) {
  const FullModel m(zigzag());
  std::int64_t steps = 0;
  for (auto _ : state) {
    NullSink sink;
    const auto stats =
        spp::integrate::integrateDopri5(m, start(), 0.0, spp::integrate::Dopri5Settings{},
                                        spp::integrate::SampleClock(0.0, 0.01, 1000.0), sink);
    steps = stats.accepted;
    benchmark::DoNotOptimize(sink.last);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Dopri5Run)->Unit(benchmark::kMillisecond)->Iterations(3);

// What `spp simulate scenes/bench/rk4_1e7.toml --csv /dev/null` does, minus start-up.
void BM_SimulateScene1e7(benchmark::State& state) {
  const spp::scene::Scene scene =
      spp::scene::loadScene(std::string(SPP_SOURCE_DIR) + "/scenes/bench/rk4_1e7.toml");
  std::FILE* null = std::fopen("/dev/null", "wb");
  for (auto _ : state) {
    spp::output::CsvWriter writer(null);
    writer.header();
    spp::simulation::RunCallbacks callbacks;
    callbacks.onSample = [&](const spp::simulation::Sample& s) { writer.row(s); };
    spp::simulation::run(scene.run, 0.01, callbacks);
    writer.finish("/dev/null");
  }
  std::fclose(null);
  state.counters["ns/step"] = benchmark::Counter(
      1e7, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulateScene1e7)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
