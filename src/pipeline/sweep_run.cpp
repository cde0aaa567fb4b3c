#include "pipeline/sweep_run.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "output/atomic_file.h"
#include "pipeline/classify_run.h"
#include "simulation/run.h"

namespace spp::pipeline {

std::vector<SweepPoint> runSweep(const scene::Sweep& sweep, unsigned threads,
                                 const std::function<void(std::int64_t, std::int64_t)>& onPoint) {
  std::vector<SweepPoint> points;
  for (int k = 0; k < sweep.y.steps; ++k) {
    for (int i = 0; i < sweep.x.steps; ++i) {
      for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
        points.push_back({i, k, init, sweep.x.value(i), sweep.y.value(k), {}, {}});
      }
    }
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::mutex reporting;
  auto work = [&] {
    for (std::size_t j = next++; j < points.size(); j = next++) {
      SweepPoint& p = points[j];
      try {
        p.result = classifyScene(sweep.sceneAt(p.i, p.k, p.init));
      } catch (const simulation::SimulationFailure& e) {
        // One diverging point does not sink the diagram; it is reported.
        p.failure = e.what();
      }
      const std::int64_t finished = ++done;
      if (onPoint) {
        std::lock_guard lock(reporting);
        onPoint(finished, static_cast<std::int64_t>(points.size()));
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return points;
}

void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path) {
  output::AtomicFile file(path);
  std::FILE* out = file.handle();
  std::fputs("x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta\n", out);
  auto number = [&](const std::optional<double>& v) {
    if (v) {
      std::fprintf(out, ",%.10g", *v);
    } else {
      std::fputs(",", out);
    }
  };
  for (const SweepPoint& p : points) {
    const analysis::Classification& c = p.result;
    std::fprintf(out, "%.10g,%.10g,%zu,%s", p.x, p.y, p.init,
                 p.failure.empty() ? std::string(analysis::toString(c.motion)).c_str() : "failed");
    number(c.period);
    number(c.omega && c.omega0 ? std::optional(*c.omega / *c.omega0) : std::nullopt);
    number(c.vMean);
    number(c.sMean);
    number(c.eta);
    std::fputs("\n", out);
  }
  file.commit();
}

}  // namespace spp::pipeline
