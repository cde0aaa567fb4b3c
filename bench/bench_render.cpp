// Frame costs at 1280x720 on Mesa's llvmpipe: the draw (with each kind of
// antialiasing), the PNG encoding, and `spp render` end to end.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "frame/particle_view.h"
#include "output/png_writer.h"
#include "pipeline/render_outputs.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "util/allocator.h"

namespace {

const std::string kScene = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml";

// A trail of 600 points (30 time units every 0.05), made once: the
// benchmarks time what their names say, not the making of their input.
void fillTrail(spp::frame::Trail& trail) {
  for (int i = 0; i < 600; ++i) {
    const double t = 0.05 * i;
    trail.push(t, {3 * std::sin(0.5 * t), -1.3 * t});
  }
}

spp::frame::Frame typicalFrame(const spp::scene::Scene& scene, const spp::frame::Trail& trail) {
  spp::simulation::Sample s;
  s.t = 0.05 * 599;
  s.x = 3 * std::sin(0.5 * s.t);
  s.y = -1.3 * s.t;
  s.v1 = 1.1;
  s.v2 = -1.2;
  s.polar.v = std::hypot(s.v1, s.v2);
  s.polar.s = 1.2;
  s.polar.theta = 0.6;
  const spp::frame::RunCaption caption{scene.displayTitle(), scene.run.parameters,
                                       scene.run.equations};
  return spp::frame::describeParticleFrame(
      {s, trail, scene.render.particle, caption, 1280, 720, std::nullopt});
}

void drawFrame(benchmark::State& state, spp::render::Antialias aa) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
  fillTrail(trail);
  const spp::frame::Frame f = typicalFrame(scene, trail);
  spp::render::Renderer renderer(1280, 720, aa);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.draw(f).data());
}
void BM_DrawAnalytic(benchmark::State& s) { drawFrame(s, spp::render::Antialias::kAnalytic); }
void BM_DrawMsaa4(benchmark::State& s) { drawFrame(s, spp::render::Antialias::kMsaa4); }
void BM_DrawNoAntialias(benchmark::State& s) { drawFrame(s, spp::render::Antialias::kNone); }
BENCHMARK(BM_DrawAnalytic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawMsaa4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawNoAntialias)->Unit(benchmark::kMillisecond);

// The frame description alone (shapes, labels, camera; no GL).
void BM_DescribeFrame(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
  fillTrail(trail);
  for (auto _ : state) benchmark::DoNotOptimize(typicalFrame(scene, trail).views.size());
}
BENCHMARK(BM_DescribeFrame)->Unit(benchmark::kMicrosecond);

// The PNG encoding alone, into memory: no file, no disk.
void BM_PngLevel(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
  fillTrail(trail);
  spp::render::Renderer renderer(1280, 720, spp::render::Antialias::kAnalytic);
  const std::vector<std::uint8_t> pixels = renderer.draw(typicalFrame(scene, trail));
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes =
        spp::output::encodePng(pixels.data(), 1280, 720, static_cast<int>(state.range(0))).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_PngLevel)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

// The whole pipeline: simulation, frame description, draw, PNG on worker
// threads; the frames of the shipped zigzag-1 scene. A pass simulating the
// run before the first frame (the fit camera, portrait layouts) is reported
// apart; this scene has none.
void BM_RenderScene(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  const std::string dir = (std::filesystem::temp_directory_path() / "spp_bench_frames").string();
  spp::pipeline::RenderReport report;
  spp::pipeline::RenderOutputs outputs;
  outputs.directory = dir;
  outputs.policy = spp::pipeline::FolderPolicy::kForce;
  for (auto _ : state) report = spp::pipeline::renderToOutputs(scene, outputs, {});
  state.counters["frames"] = static_cast<double>(report.frames);
  state.counters["frames/s"] = report.framesPerSecond;
  state.counters["prepass_s"] = report.prepassSeconds;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RenderScene)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

// As spp's own main: every benchmark that draws frames runs under the
// allocator setting that spp renders with.
int main(int argc, char** argv) {
  spp::util::tuneAllocator();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
