// Frame costs at 1280x720 on Mesa's llvmpipe: the draw (with each kind of
// antialiasing), the PNG encoding, and `spp render` end to end.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <filesystem>

#include "frame/particle_view.h"
#include "output/png_writer.h"
#include "pipeline/render_outputs.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

namespace {

const std::string kScene = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml";

spp::frame::Frame typicalFrame(const spp::scene::Scene& scene, spp::frame::Trail& trail) {
  spp::simulation::Sample s;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.05 * i;
    s.t = t;
    s.x = 3 * std::sin(0.5 * t);
    s.y = -1.3 * t;
    trail.push(t, {s.x, s.y});
  }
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
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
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

void BM_DescribeFrame(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(typicalFrame(scene, trail).views.size());
}
BENCHMARK(BM_DescribeFrame)->Unit(benchmark::kMicrosecond);

void BM_PngLevel(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  spp::frame::Trail trail(scene.render.particle.trail, 0.05);
  spp::render::Renderer renderer(1280, 720, spp::render::Antialias::kAnalytic);
  const std::vector<std::uint8_t> pixels = renderer.draw(typicalFrame(scene, trail));
  const std::string path = (std::filesystem::temp_directory_path() / "spp_bench.png").string();
  for (auto _ : state) {
    spp::output::writePng(path, pixels.data(), 1280, 720, static_cast<int>(state.range(0)));
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_PngLevel)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

// The whole pipeline: simulation, frame description, draw, PNG on a worker
// thread; 751 frames of the shipped zigzag-1 scene.
void BM_RenderScene(benchmark::State& state) {
  const spp::scene::Scene scene = spp::scene::loadScene(kScene);
  const std::string dir = (std::filesystem::temp_directory_path() / "spp_bench_frames").string();
  double fps = 0;
  spp::pipeline::RenderOutputs outputs;
  outputs.directory = dir;
  outputs.policy = spp::pipeline::FolderPolicy::kForce;
  for (auto _ : state) fps = spp::pipeline::renderToOutputs(scene, outputs, {}).framesPerSecond;
  state.counters["frames/s"] = fps;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RenderScene)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
