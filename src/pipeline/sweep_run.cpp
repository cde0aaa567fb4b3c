#include "pipeline/sweep_run.h"

#include <algorithm>
#include <atomic>
#include <cmath>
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

std::optional<double> measureOf(const analysis::Classification& c, const std::string& measure) {
  if (measure == "omega_over_omega0") {
    return c.omegaRatio();
  }
  if (measure == "eta") return c.eta;
  if (measure == "v_mean") return c.vMean;
  if (measure == "s_mean") return c.sMean;
  if (measure == "period") return c.period;
  return std::nullopt;
}

std::vector<SweepPoint> runScan(const scene::Sweep& sweep, unsigned threads,
                                const std::function<void(std::int64_t, std::int64_t)>& onPoint) {
  if (!sweep.continuation) return runSweep(sweep, threads, onPoint);
  const int n = sweep.x.steps;
  struct Branch {
    std::size_t init;
    int direction;
  };
  std::vector<Branch> branches;
  for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
    branches.push_back({init, +1});
    branches.push_back({init, -1});
  }
  // From `start` (or the branch's own end) to the far end of the axis.
  auto firstOf = [&](const Branch& branch) {
    int first = branch.direction > 0 ? 0 : n - 1;
    if (sweep.start && n > 1) {
      const double at = (*sweep.start - sweep.x.from) / (sweep.x.to - sweep.x.from) * (n - 1);
      first = std::clamp(static_cast<int>(std::lround(at)), 0, n - 1);
    }
    return first;
  };
  auto countOf = [&](const Branch& b) { return b.direction > 0 ? n - firstOf(b) : firstOf(b) + 1; };
  std::vector<std::vector<SweepPoint>> results(branches.size());
  std::int64_t total = 0;
  for (const Branch& b : branches) total += countOf(b);
  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::mutex reporting;
  auto work = [&] {
    for (std::size_t b = next++; b < branches.size(); b = next++) {
      const Branch& branch = branches[b];
      std::optional<scene::InitialConditions> carried;
      const int first = firstOf(branch), count = countOf(branch);
      for (int step = 0; step < count; ++step) {
        const int i = first + branch.direction * step;
        SweepPoint p{i, 0, branch.init, sweep.x.value(i), NAN, {}, {}, branch.direction};
        scene::Scene scene = sweep.sceneAt(i, 0, branch.init);
        if (carried) scene.initial = *carried;
        scene::InitialConditions end;
        try {
          p.result = classifyScene(scene, 20000.0, &end);
          carried = end;
        } catch (const simulation::SimulationFailure& e) {
          p.failure = e.what();
          carried.reset();  // start the branch again from its initial state
        }
        results[b].push_back(std::move(p));
        const std::int64_t finished = ++done;
        if (onPoint) {
          std::lock_guard lock(reporting);
          onPoint(finished, total);
        }
      }
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::vector<SweepPoint> points;
  for (auto& r : results) {
    // Each branch in increasing x, for the table.
    std::sort(r.begin(), r.end(),
              [](const SweepPoint& a, const SweepPoint& b) { return a.x < b.x; });
    points.insert(points.end(), r.begin(), r.end());
  }
  return points;
}

void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path, bool scan) {
  output::AtomicFile file(path);
  std::FILE* out = file.handle();
  std::fputs(scan ? "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta,branch\n"
                  : "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta\n",
             out);
  auto number = [&](const std::optional<double>& v) {
    if (v) {
      std::fprintf(out, ",%.10g", *v);
    } else {
      std::fputs(",", out);
    }
  };
  for (const SweepPoint& p : points) {
    const analysis::Classification& c = p.result;
    if (scan) {
      std::fprintf(
          out, "%.10g,,%zu,%s", p.x, p.init,
          p.failure.empty() ? std::string(analysis::toString(c.motion)).c_str() : "failed");
    } else {
      std::fprintf(
          out, "%.10g,%.10g,%zu,%s", p.x, p.y, p.init,
          p.failure.empty() ? std::string(analysis::toString(c.motion)).c_str() : "failed");
    }
    number(c.period);
    number(c.omegaRatio());
    number(c.vMean);
    number(c.sMean);
    number(c.eta);
    if (scan) std::fputs(p.branch > 0 ? ",up" : p.branch < 0 ? ",down" : ",", out);
    std::fputs("\n", out);
  }
  file.commit();
}

}  // namespace spp::pipeline
