#include <pybind11/stl.h>

#include <optional>

#include "output/classification_json.h"
#include "pipeline/basins.h"
#include "pipeline/basins_json.h"
#include "pipeline/classify_run.h"
#include "pipeline/continuation_run.h"
#include "pipeline/run_limits.h"
#include "pipeline/scan_continuation.h"
#include "python/bindings.h"
#include "python/interruptible.h"
#include "python/scene_handle.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/overrides.h"
#include "scene/sweep.h"

// classify, basins and continue: the runs of those commands, their JSON as the
// commands print it (the package's __init__.py reads it with json.loads).
namespace spp::python {
namespace {

std::string classify(const SceneHandle& h, const py::object& progress) {
  pipeline::checkClassifiable(h.scene);
  std::string json;
  runInterruptibly(progress, [&](const Report& report) {
    const analysis::Classification c =
        pipeline::classifyRun(h.scene.run, pipeline::kClassifyTimeLimit, nullptr,
                              [&](double t) { report(t, pipeline::kClassifyTimeLimit); });
    json = output::classificationJson(c);
  });
  return json;
}

std::string basins(const SceneHandle& given, std::optional<std::int64_t> samples,
                   std::optional<std::int64_t> seed, unsigned threads, const py::object& progress) {
  // As `spp basins --samples --seed`: overrides of the scene's keys.
  std::vector<scene::Override> overrides;
  if (samples) {
    if (*samples < 1 || static_cast<double>(*samples) > scene::kMaxBasinSamples) {
      throw scene::InputError({.origin = "samples"}, "",
                              "must be from 1 to " + scene::formatCount(scene::kMaxBasinSamples) +
                                  ", got " + std::to_string(*samples));
    }
    overrides.push_back({"basins.samples", std::to_string(*samples)});
  }
  if (seed) overrides.push_back({"basins.seed", std::to_string(*seed)});
  if (threads > scene::kMaxThreads) {
    throw scene::InputError({.origin = "threads"}, "",
                            "must be at most " + std::to_string(scene::kMaxThreads));
  }
  const SceneHandle h = overrides.empty() ? given : withOverrides(given, overrides);
  pipeline::checkClassifiable(h.scene);
  const scene::BasinSettings& b = h.scene.basins;
  const std::vector<simulation::InitialState> starts = simulation::drawInitialStates(
      b.box, h.scene.run.equations, b.samples, static_cast<std::uint64_t>(b.seed));
  std::string json;
  runInterruptibly(progress, [&](const Report& report) {
    const pipeline::Basins found =
        pipeline::findBasins(h.scene.run, starts, threads, [&](std::int64_t done, std::int64_t) {
          report(static_cast<double>(done), static_cast<double>(b.samples));
        });
    json = pipeline::basinsJson(found, h.scene.run.equations);
  });
  return json;
}

// The special points' lines of `spp continue`; the table and the points'
// JSON go where the caller says (the package reads them back).
std::vector<std::string> continueBranch(const SceneHandle& h, const std::string& param, double to,
                                        const std::string& table, const std::string& points,
                                        const py::object& progress) {
  const model::ParameterInfo& parameter = pipeline::continuationParameter(param, "param");
  if (const auto problem = scene::rangeProblem(to, parameter.range))
    throw scene::InputError({.origin = "to"}, "", *problem);
  pipeline::checkClassifiable(h.scene);
  std::vector<std::string> lines;
  runInterruptibly(progress, [&](const Report&) {
    const pipeline::ContinuationResult r = pipeline::continueAttractor(h.scene, parameter, to);
    pipeline::writeContinuationTable(r, table);
    pipeline::writeSpecialPoints(r, points);
    lines = r.specialLines();
  });
  return lines;
}

// The lines of `spp continue SCAN.toml` ("branch 2 torus model.g = ..."), its
// table and points written where the caller says.
std::vector<std::string> continueScan(const std::string& path,
                                      const std::vector<std::pair<std::string, std::string>>& sets,
                                      const std::string& table, const std::string& points,
                                      const py::object& progress) {
  std::vector<scene::Override> overrides;
  for (const auto& [key, value] : sets)
    overrides.push_back(scene::parseOverride(key + "=" + value));
  const scene::Sweep scan = scene::loadSweep(path, overrides);
  std::vector<std::string> lines;
  runInterruptibly(progress, [&](const Report&) {
    const std::vector<pipeline::ScanBranch> branches = pipeline::continueScan(scan);
    pipeline::writeScanTable(branches, table);
    pipeline::writeScanSpecialPoints(branches, points);
    for (std::size_t k = 0; k < branches.size(); ++k) {
      for (const pipeline::ContinuationResult* r : {&branches[k].down, &branches[k].up}) {
        for (const std::string& line : r->specialLines())
          lines.push_back("branch " + std::to_string(k) + " " + line);
      }
    }
  });
  return lines;
}

}  // namespace

void bindAnalysis(py::module_& m) {
  m.def("classify", &classify, py::arg("scene"), py::arg("progress"));
  m.def("basins", &basins, py::arg("scene"), py::arg("samples"), py::arg("seed"),
        py::arg("threads"), py::arg("progress"));
  m.def("continue_branch", &continueBranch, py::arg("scene"), py::arg("param"), py::arg("to"),
        py::arg("table"), py::arg("points"), py::arg("progress"));
  m.def("continue_scan", &continueScan, py::arg("path"), py::arg("overrides"), py::arg("table"),
        py::arg("points"), py::arg("progress"));
}

}  // namespace spp::python
