#include <pybind11/stl.h>

#include "pipeline/run_limits.h"
#include "pipeline/sweep_run.h"
#include "python/bindings.h"
#include "python/interruptible.h"
#include "scene/limits.h"
#include "scene/sweep.h"

// spp.sweep: the runs of `spp diagram` and its --table, written where the
// package says (it reads the table back into numpy arrays).
namespace spp::python {
namespace {

constexpr const char* kNoFile = "<spp.sweep>";

void sweep(const std::string& path, const std::vector<std::pair<std::string, std::string>>& sets,
           unsigned threads, bool exact, const std::string& table, const py::object& progress) {
  std::vector<scene::Override> overrides;
  for (const auto& [key, value] : sets)
    overrides.push_back(scene::parseOverride(key + "=" + value));
  const scene::Sweep s =
      path.empty() ? scene::parseSweep("", kNoFile, overrides) : scene::loadSweep(path, overrides);
  pipeline::checkClassifiable(s.base);
  if (threads > scene::kMaxThreads) {
    throw scene::InputError({.origin = "threads"}, "",
                            "must be at most " + std::to_string(scene::kMaxThreads));
  }
  runInterruptibly(progress, [&](const Report& report) {
    const auto classify = s.isScan() ? pipeline::runScan : pipeline::runSweep;
    // Both write the table (settings.table) as `spp diagram --table` does.
    classify(s, {.threads = threads, .exact = exact, .table = table},
             [&](std::int64_t done, std::int64_t total) { report(double(done), double(total)); });
  });
}

}  // namespace

void bindSweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("path"), py::arg("overrides"), py::arg("threads"),
        py::arg("exact"), py::arg("table"), py::arg("progress"));
}

}  // namespace spp::python
